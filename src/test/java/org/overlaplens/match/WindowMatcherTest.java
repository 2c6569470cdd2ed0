package org.overlaplens.match;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

class WindowMatcherTest {

	/** Report geometry with distractors and confusers 12-25 px away (outside w = 10). */
	private static SyntheticMontage montage;
	/** Confusers 2-8 px away, inside the window: near copies of a point's descriptor beside it. */
	private static SyntheticMontage crowded;

	@BeforeAll
	static void data() {
		final double k = 2e-11 * 36;
		montage = new SyntheticMontage(2048, k, 860, 1126, 0.004, 0.3, 0.2, 0.3, 12, 25, 21);
		crowded = new SyntheticMontage(2048, k, 860, 1126, 0.004, 0.3, 0.2, 0.3, 2, 8, 22);
	}

	private static double[] precisionRecall(final SyntheticMontage m, final int ta, final int tb,
		final List<FeatureMatch> matches)
	{
		int good = 0;
		for (final FeatureMatch fm : matches)
			if (m.isTrue(ta, fm, tb)) good++;
		return new double[] { good / (double) matches.size(), good / (double) m.truePairs(ta, tb) };
	}

	@Test
	void findsTheTruePairsAndNothingOutsideTheWindow() {
		for (final int[] p : new int[][] { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } }) {
			final TileGeometry ta = montage.tiles.get(p[0]), tb = montage.tiles.get(p[1]);
			final FeatureIndex a = new FeatureIndex(montage.features.get(p[0]));
			final FeatureIndex b = new FeatureIndex(montage.features.get(p[1]));
			final List<FeatureMatch> matches = new WindowMatcher().match(a, ta, b, tb);
			final double[] pr = precisionRecall(montage, p[0], p[1], matches);
			final String what = "T" + p[0] + "T" + p[1] + ": " + matches.size() + " matches, precision " + pr[0] +
				", recall " + pr[1];
			assertTrue(pr[0] > 0.95 && pr[1] > 0.95, what);
			for (final FeatureMatch fm : matches) {
				final double[] e = WindowMatcher.predictionError(a, ta, fm.indexA, b, tb, fm.indexB);
				assertTrue(Math.hypot(e[0], e[1]) <= 10, "match outside the window: " + fm);
				assertTrue(fm.distanceSquared < 200 * 200);
			}
			for (int k = 1; k < matches.size(); k++)
				assertTrue(matches.get(k - 1).indexA < matches.get(k).indexA, "ordered by A's index");
		}
	}

	@Test
	void aSmallWindowMissesPairsThatTheOffsetsDoNotPredict() {
		// with B's offset 8 px off, a 3 px window cannot reach the partners, a 10 px one can
		final TileGeometry ta = montage.tiles.get(0), tb = montage.tiles.get(1).shifted(8, 0);
		final List<FeatureMatch> small = new WindowMatcher().window(3).match(montage.features.get(0), ta, montage.features
			.get(1), tb);
		final List<FeatureMatch> normal = new WindowMatcher().match(montage.features.get(0), ta, montage.features.get(1),
			tb);
		assertTrue(small.size() < 0.01 * normal.size(), small.size() + " vs " + normal.size());
	}

	/**
	 * Why mutual best is on by default: where a repeated structure sits next to the true partner (inside
	 * the window), a feature of A whose own partner is missing picks B's feature of the neighbour; requiring
	 * that B's feature picks it back removes most of these at almost no loss of true pairs.
	 */
	@Test
	void mutualBestRemovesConfusionsAtNegligibleCost() {
		final TileGeometry ta = crowded.tiles.get(0), tb = crowded.tiles.get(1);
		final FeatureIndex a = new FeatureIndex(crowded.features.get(0)), b = new FeatureIndex(crowded.features.get(1));
		final double[] one = precisionRecall(crowded, 0, 1, new WindowMatcher().mutual(false).match(a, ta, b, tb));
		final double[] mutual = precisionRecall(crowded, 0, 1, new WindowMatcher().mutual(true).match(a, ta, b, tb));
		final double[] ratio = precisionRecall(crowded, 0, 1, new WindowMatcher().mutual(false).ratio(0.8).match(a, ta,
			b, tb));
		final String what = String.format(java.util.Locale.ROOT,
			"precision/recall one-way %.4f/%.4f, mutual %.4f/%.4f, ratio 0.8 %.4f/%.4f", one[0], one[1], mutual[0],
			mutual[1], ratio[0], ratio[1]);
		System.out.println("WindowMatcherTest: " + what);
		assertTrue(mutual[0] > one[0] + 0.02, what);
		assertTrue(mutual[0] > 0.99, what);
		assertTrue(mutual[1] > one[1] - 0.01, what);
		// Lowe's ratio test alone does not help here: the wrong partner is clearly the closest one
		assertTrue(ratio[0] < mutual[0] - 0.02, what);
	}

	@Test
	void outputIsTheSameForAnyNumberOfThreadsAndRuns() {
		final SyntheticMontage m = montage;
		final List<FeatureMatch> one = new WindowMatcher().threads(1).match(m.features.get(0), m.tiles.get(0), m.features
			.get(1), m.tiles.get(1));
		final List<FeatureMatch> four = new WindowMatcher().threads(4).match(m.features.get(0), m.tiles.get(0), m.features
			.get(1), m.tiles.get(1));
		assertEquals(one.size(), four.size());
		for (int k = 0; k < one.size(); k++) {
			assertEquals(one.get(k).indexA, four.get(k).indexA);
			assertEquals(one.get(k).indexB, four.get(k).indexB);
			assertEquals(one.get(k).distanceSquared, four.get(k).distanceSquared);
		}
	}

	@Test
	void pointMatchesCarryRawCoordinatesAndTileIds() {
		final SyntheticMontage m = montage;
		final List<Overlap> pairs = OverlapFinder.pairs(m.tiles);
		final List<FeatureIndex> idx = new java.util.ArrayList<>();
		for (final List<org.overlaplens.sift.Feature> f : m.features) idx.add(new FeatureIndex(f));
		final List<PairMatches> all = new WindowMatcher().matchPairs(pairs, m.tiles, idx);
		assertEquals(6, all.size());
		final PairMatches first = all.get(0);
		final List<PointMatch> pm = first.toPointMatches(m.tiles, m.features);
		assertEquals(first.size(), pm.size());
		assertEquals("p100", pm.get(0).tileA);
		assertEquals("p101", pm.get(0).tileB);
		assertEquals(m.features.get(0).get(first.matches.get(0).indexA).x, pm.get(0).xa, 0);
		assertEquals(m.features.get(1).get(first.matches.get(0).indexB).y, pm.get(0).yb, 0);
	}

	/** Two features per tile, descriptors 0 and (all values v). */
	private static java.util.List<org.overlaplens.sift.Feature> pair(final double x, final double y, final int v) {
		final byte[] d0 = new byte[128], d1 = new byte[128];
		java.util.Arrays.fill(d1, (byte) v);
		return java.util.Arrays.asList(new org.overlaplens.sift.Feature(x, y, 2, 0, d0), new org.overlaplens.sift.Feature(
			x + 30, y, 2, 0, d1));
	}

	@Test
	void extremeWindowsNormsAndPredictionsStayDefined() {
		final TileGeometry a = TileGeometry.translated("a", 100, 100, 0, 0);
		final TileGeometry b = TileGeometry.translated("b", 100, 100, 0, 0);
		final java.util.List<org.overlaplens.sift.Feature> fa = pair(10, 10, 3), fb = pair(10.5, 10, 3);
		// norm^2 beyond int (t = 1e10 -> t^2 saturates): every nearest neighbour within the window matches
		assertEquals(2, new WindowMatcher().norm(1e10).match(fa, a, fb, b).size());
		assertEquals(2, new WindowMatcher().norm(Double.MAX_VALUE).match(fa, a, fb, b).size());
		// t just above 0: only identical descriptors (d^2 = 0 < t^2)
		assertEquals(2, new WindowMatcher().norm(Double.MIN_VALUE).match(fa, a, fb, b).size());
		assertEquals(0, new WindowMatcher().norm(Double.MIN_VALUE).match(fa, a, pair(10.5, 10, 4), b).stream()
			.filter(m -> m.indexA == 1).count());
		// an infinite window: one grid cell, still the nearest descriptor (mutual best keeps both)
		final List<FeatureMatch> wide = new WindowMatcher().window(Double.POSITIVE_INFINITY).match(fa, a, fb, b);
		assertEquals(2, wide.size());
		for (final FeatureMatch m : wide) assertEquals(m.indexA, m.indexB);
		// a tile whose affine sends every point to NaN predicts nowhere: no match, no exception
		final TileGeometry nan = new TileGeometry("n", 100, 100, new double[] { 1, 0, 0, 1, Double.NaN, 0 });
		assertEquals(0, new WindowMatcher().match(fa, a, fb, nan).size());
	}

	@Test
	void theSquaredNormBoundIsExact() {
		assertEquals(39999, WindowMatcher.maxDistanceSquared(200), "d < 200 <=> d^2 <= 39999");
		assertEquals(40000, WindowMatcher.maxDistanceSquared(Math.nextUp(200.0)));
		// Math.sqrt(17) lies above the root (its square in doubles rounds to 17): distance sqrt(17) is below it
		assertEquals(17, WindowMatcher.maxDistanceSquared(Math.sqrt(17)));
		assertEquals(16, WindowMatcher.maxDistanceSquared(Math.nextDown(Math.sqrt(17))));
		assertEquals(0, WindowMatcher.maxDistanceSquared(Double.MIN_VALUE), "t^2 underflows: equal descriptors only");
		assertEquals(0, WindowMatcher.maxDistanceSquared(1));
		assertEquals(Integer.MAX_VALUE - 1, WindowMatcher.maxDistanceSquared(Double.POSITIVE_INFINITY));
	}
}
