package org.overlaplens.match;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.overlaplens.sift.Feature;

class TranslationEstimatorTest {

	private static SyntheticMontage distorted, flat, decoys;

	@BeforeAll
	static void data() {
		distorted = SyntheticMontage.report(2048, 0.004, 11);
		// half of the points have a near copy 10-60 px away in some tile: wrong votes inside the tolerance
		decoys = new SyntheticMontage(2048, 2e-11 * 36, 860, 1126, 0.004, 0.3, 0.2, 0.5, 10, 60, 13);
		flat = new SyntheticMontage(2048, 0, 1024, 1024, 0.004, 0.3, 0.2, 0, 0, 0, 12);
	}

	/**
	 * What the correction should be: the offset error undone, plus the mean disagreement the distortion
	 * leaves between the two tiles' true partners at the true offsets (a translation cannot remove more).
	 */
	private static double[] expected(final SyntheticMontage m, final int ta, final int tb, final double ex,
		final double ey)
	{
		final java.util.Map<Integer, Feature> inA = new java.util.HashMap<>();
		for (int i = 0; i < m.features.get(ta).size(); i++)
			if (m.pointIds.get(ta)[i] >= 0) inA.put(m.pointIds.get(ta)[i], m.features.get(ta).get(i));
		double sx = 0, sy = 0;
		int n = 0;
		final double[] wa = new double[2], wb = new double[2];
		for (int j = 0; j < m.features.get(tb).size(); j++) {
			final Feature a = inA.get(m.pointIds.get(tb)[j]);
			if (a == null) continue;
			final Feature b = m.features.get(tb).get(j);
			m.tiles.get(ta).toWorld(a.x, a.y, wa);
			m.tiles.get(tb).toWorld(b.x, b.y, wb);
			sx += wa[0] - wb[0];
			sy += wa[1] - wb[1];
			n++;
		}
		return new double[] { sx / n - ex, sy / n - ey };
	}

	@Test
	void recoversTheReportedOffsetErrorOnAnUndistortedPair() {
		final TileGeometry wrong = flat.tiles.get(1).shifted(37, -45);
		final TranslationEstimate e = new TranslationEstimator().estimate(flat.features.get(0), flat.tiles.get(0),
			flat.features.get(1), wrong);
		assertEquals(-37, e.dx, 0.1, e.toString());
		assertEquals(45, e.dy, 0.1, e.toString());
		assertTrue(e.isReliable(20), e.toString());
	}

	@Test
	void recoversTheOffsetErrorToHalfAPixelUnderDistortion() {
		for (final int[] pair : new int[][] { { 0, 1 }, { 0, 2 }, { 1, 3 } }) {
			final TileGeometry wrong = distorted.tiles.get(pair[1]).shifted(37, -45);
			final TranslationEstimate e = new TranslationEstimator().estimate(distorted.features.get(pair[0]),
				distorted.tiles.get(pair[0]), distorted.features.get(pair[1]), wrong);
			final double[] want = expected(distorted, pair[0], pair[1], 37, -45);
			assertEquals(want[0], e.dx, 0.5, "T" + pair[0] + "T" + pair[1] + " " + e);
			assertEquals(want[1], e.dy, 0.5, "T" + pair[0] + "T" + pair[1] + " " + e);
			assertTrue(e.isReliable(20), e.toString());
		}
	}

	@Test
	void wrongPartnersInsideTheToleranceDoNotBiasTheMode() {
		for (final int[] pair : new int[][] { { 0, 1 }, { 0, 2 } }) {
			final TileGeometry wrong = decoys.tiles.get(pair[1]).shifted(37, -45);
			final TranslationEstimate e = new TranslationEstimator().estimate(decoys.features.get(pair[0]), decoys.tiles
				.get(pair[0]), decoys.features.get(pair[1]), wrong);
			final double[] want = expected(decoys, pair[0], pair[1], 37, -45);
			final String what = "T" + pair[0] + "T" + pair[1] + " " + e + ", want " + java.util.Arrays.toString(want);
			assertTrue(e.support < e.votes * 0.95, "the decoys must vote: " + what);
			assertEquals(want[0], e.dx, 0.5, what);
			assertEquals(want[1], e.dy, 0.5, what);
		}
	}

	@Test
	void toleratesFiftyPixelsOnBothAxesButNotBeyondTheTolerance() {
		final TileGeometry wrong = flat.tiles.get(2).shifted(-50, 50);
		final TranslationEstimate e = new TranslationEstimator().estimate(flat.features.get(0), flat.tiles.get(0),
			flat.features.get(2), wrong);
		assertEquals(50, e.dx, 0.1, e.toString());
		assertEquals(-50, e.dy, 0.1, e.toString());
		final TileGeometry tooFar = flat.tiles.get(2).shifted(-90, 0);
		final TranslationEstimate f = new TranslationEstimator().tolerance(64).estimate(flat.features.get(0), flat.tiles
			.get(0), flat.features.get(2), tooFar);
		assertFalse(f.isReliable(20) && Math.abs(f.dx - 90) < 1, "an error beyond the tolerance cannot be found: " + f);
	}

	@Test
	void randomDescriptorsGiveNoReliableEstimate() {
		final List<Feature> a = new ArrayList<>(), b = new ArrayList<>();
		final java.util.SplittableRandom rnd = new java.util.SplittableRandom(5);
		for (int i = 0; i < 3000; i++) {
			a.add(randomFeature(rnd));
			b.add(randomFeature(rnd));
		}
		final TileGeometry ta = TileGeometry.translated("a", 400, 400, 0, 0);
		final TranslationEstimate e = new TranslationEstimator().norm(400).estimate(a, ta, b, ta);
		assertFalse(e.isReliable(20), e.toString());
	}

	private static Feature randomFeature(final java.util.SplittableRandom rnd) {
		final byte[] d = new byte[128];
		for (int i = 0; i < 128; i++) d[i] = (byte) rnd.nextInt(120);
		return new Feature(rnd.nextDouble() * 400, rnd.nextDouble() * 400, 2, 0, d);
	}

	@Test
	void correctedOffsetsOfTheWholeBlockLetTheWindowMatcherFindThePairs() {
		final double[][] err = { { 0, 0 }, { 37, -45 }, { -50, 20 }, { 25, 48 } };
		final List<TileGeometry> approx = new ArrayList<>();
		for (int t = 0; t < 4; t++) approx.add(distorted.tiles.get(t).shifted(err[t][0], err[t][1]));
		final List<FeatureIndex> idx = new ArrayList<>();
		for (final List<Feature> f : distorted.features) idx.add(new FeatureIndex(f));
		// overlaps of the approximate placement (off by up to 50 px)
		final List<Overlap> pairs = OverlapFinder.pairs(approx);
		assertEquals(6, pairs.size());
		final int[] a = new int[6], b = new int[6];
		final List<TranslationEstimate> e = new ArrayList<>();
		for (int k = 0; k < 6; k++) {
			a[k] = pairs.get(k).index(0);
			b[k] = pairs.get(k).index(1);
			e.add(new TranslationEstimator().estimate(idx.get(a[k]), approx.get(a[k]), idx.get(b[k]), approx.get(b[k])));
		}
		final double[][] c = OffsetSolver.solve(4, 0, a, b, e, 20);
		final List<TileGeometry> fixed = new ArrayList<>();
		for (int t = 0; t < 4; t++) {
			fixed.add(approx.get(t).shifted(c[t][0], c[t][1]));
			// back to the truth up to the distortion's mean disagreement (a pixel or two here)
			assertEquals(distorted.tiles.get(t).offsetX(), fixed.get(t).offsetX(), 3, "tile " + t + " " + e);
			assertEquals(distorted.tiles.get(t).offsetY(), fixed.get(t).offsetY(), 3, "tile " + t + " " + e);
		}
		for (final PairMatches pm : new WindowMatcher().matchPairs(OverlapFinder.pairs(fixed), fixed, idx)) {
			int good = 0;
			for (final FeatureMatch fm : pm.matches)
				if (distorted.isTrue(pm.indexA, fm, pm.indexB)) good++;
			final double recall = good / (double) distorted.truePairs(pm.indexA, pm.indexB);
			assertTrue(recall > 0.95 && good > 0.95 * pm.size(), "T" + pm.indexA + "T" + pm.indexB + ": recall " +
				recall + ", " + good + " of " + pm.size());
		}
	}

	@Test
	void isDeterministic() {
		final TileGeometry wrong = distorted.tiles.get(1).shifted(20, 10);
		final TranslationEstimate e1 = new TranslationEstimator().estimate(distorted.features.get(0), distorted.tiles
			.get(0), distorted.features.get(1), wrong);
		final TranslationEstimate e2 = new TranslationEstimator().estimate(distorted.features.get(0), distorted.tiles
			.get(0), distorted.features.get(1), wrong);
		assertEquals(e1.dx, e2.dx, 0);
		assertEquals(e1.dy, e2.dy, 0);
		assertEquals(e1.support, e2.support);
	}

	/**
	 * A cross grating of the given period in world px seen by a tile at (x0, 0): a feature at each crossing,
	 * every one with the same descriptor up to noise, positions jittered by 0.2 px.
	 */
	private static List<Feature> grating(final double period, final double x0, final int size, final byte[] base,
		final java.util.SplittableRandom rnd)
	{
		final List<Feature> out = new ArrayList<>();
		for (double wy = period / 2; wy < size; wy += period)
			for (double wx = period / 2; wx < x0 + size; wx += period) {
				if (wx < x0) continue;
				final byte[] d = new byte[128];
				for (int i = 0; i < 128; i++) d[i] = (byte) Math.max(0, Math.min(255, (base[i] & 0xff) + rnd.nextInt(-4, 5)));
				out.add(new Feature(wx - x0 + 0.2 * SyntheticMontage.gauss(rnd), wy + 0.2 * SyntheticMontage.gauss(rnd), 2, 0, d));
			}
		return out;
	}

	@Test
	void aPeriodicSpecimenIsAmbiguousAndTheCorrectionNearestTheProjectsOffsetIsTaken() {
		// issue 13: on a 50 px cross grating a tile 3 px off was "corrected" by most of a period
		int ambiguous = 0;
		for (long seed = 1; seed <= 6; seed++) {
			final java.util.SplittableRandom rnd = new java.util.SplittableRandom(seed);
			final byte[] base = new byte[128];
			for (int i = 0; i < 128; i++) base[i] = (byte) (20 + rnd.nextInt(100));
			final List<Feature> a = grating(50, 0, 800, base, rnd), b = grating(50, 500, 800, base, rnd);
			final TileGeometry ta = TileGeometry.translated("a", 800, 800, 0, 0);
			// the project puts B 3 px right of and 2 px above where it is
			final TileGeometry tb = TileGeometry.translated("b", 800, 800, 503, -2);
			final TranslationEstimate e = new TranslationEstimator().estimate(a, ta, b, tb);
			assertEquals(-3, e.dx, 0.5, "seed " + seed + ": " + e);
			assertEquals(2, e.dy, 0.5, "seed " + seed + ": " + e);
			assertTrue(e.isAmbiguous(), "seed " + seed + ": " + e);
			for (final double[] alt : e.alternatives)
				assertTrue(Math.hypot(alt[0] - e.dx, alt[1] - e.dy) > 40, "a period away: " + e);
			ambiguous++;
		}
		assertEquals(6, ambiguous);
	}

	@Test
	void randomTextureIsNotAmbiguous() {
		final TileGeometry wrong = flat.tiles.get(1).shifted(37, -45);
		final TranslationEstimate e = new TranslationEstimator().estimate(flat.features.get(0), flat.tiles.get(0),
			flat.features.get(1), wrong);
		assertFalse(e.isAmbiguous(), e.toString());
	}

	/** One feature in A at (100, 100), its partner in B (same place) at (100 + dx, 100 + dy); nothing else. */
	private static TranslationEstimate single(final double dx, final double dy, final double tolerance) {
		final byte[] d = new byte[128];
		java.util.Arrays.fill(d, (byte) 7);
		final TileGeometry t = TileGeometry.translated("t", 400, 400, 0, 0);
		final List<Feature> a = new ArrayList<>(), b = new ArrayList<>();
		a.add(new Feature(100, 100, 2, 0, d));
		b.add(new Feature(100 + dx, 100 + dy, 2, 0, d));
		return new TranslationEstimator().tolerance(tolerance).estimate(a, t, b, t);
	}

	@Test
	void displacementsAtTheToleranceVoteAndBeyondOrNaNDoNot() {
		// the histogram's edge bins (a displacement of +-tolerance) and one ulp beyond; 100 + d is what the
		// estimator sees, so the bounds are taken there
		for (final double tol : new double[] { 64, 20.5, 17.3 }) {
			final double hi = 100 + tol, lo = 100 - tol;
			for (final double bx : new double[] { hi, Math.nextDown(hi), lo, Math.nextUp(lo), hi - 0.5, lo + 0.5 }) {
				final double d = bx - 100;
				if (Math.abs(d) > tol) continue; // 100 + tol rounded past the tolerance: nothing to pin
				final TranslationEstimate x = single(d, 0, tol), y = single(0, d, tol);
				assertEquals(1, x.votes, "x " + d + " within " + tol);
				assertEquals(1, y.votes, "y " + d + " within " + tol);
				// B moves by (A - B): the opposite of the displacement
				assertEquals(-d, x.dx, 1e-12, "x " + d);
				assertEquals(-d, y.dy, 1e-12, "y " + d);
			}
			for (final double bx : new double[] { Math.nextUp(Math.max(hi, 100 + Math.nextUp(tol))), Math.nextDown(Math.min(
				lo, 100 - Math.nextUp(tol))) })
			{
				final double d = bx - 100;
				assertEquals(0, single(d, 0, tol).votes, "x " + d + " beyond " + tol);
				assertEquals(0, single(0, d, tol).votes, "y " + d + " beyond " + tol);
			}
			// a non-finite feature position never reaches the histogram: the feature index refuses it
			for (final double bad : new double[] { Double.NaN, Double.POSITIVE_INFINITY }) {
				final double t = tol;
				assertThrows(IllegalArgumentException.class, () -> single(bad, 0, t));
				assertThrows(IllegalArgumentException.class, () -> single(0, bad, t));
			}
		}
	}
}
