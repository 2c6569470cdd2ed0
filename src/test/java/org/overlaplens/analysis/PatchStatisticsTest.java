package org.overlaplens.analysis;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.List;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

class PatchStatisticsTest {

	private static FourWayFixture f;

	@BeforeAll
	static void data() {
		f = new FourWayFixture(41);
	}

	@Test
	void patchMeansAndSpreadsAreWhatTheKnownModelPredicts() {
		final List<PatchStatistics.Patch> patches = PatchStatistics.compute(f.differences, f.width(), f.height(), 4);
		assertEquals(6, f.differences.size());
		assertEquals(6 * 16, patches.size());
		double largest = 0;
		for (final PatchStatistics.Patch p : patches) {
			final int[] t = FourWayFixture.tilesOf(p.pair);
			// the model's mean over the patch (a 10 x 10 grid of noise-free predictions)
			double ex = 0, ey = 0;
			for (int i = 0; i < 10; i++)
				for (int j = 0; j < 10; j++) {
					final double[] d = f.predicted(t[0], t[1], p.x0 + (i + 0.5) * (p.x1 - p.x0) / 10, p.y0 + (j + 0.5) *
						(p.y1 - p.y0) / 10);
					ex += d[0] / 100;
					ey += d[1] / 100;
				}
			largest = Math.max(largest, Math.max(Math.abs(ex), Math.abs(ey)));
			final String what = p.pair + " patch " + p.row + "," + p.col + ": n " + p.n + ", mean (" + p.meanDx + ", " +
				p.meanDy + ") sd (" + p.stdDx + ", " + p.stdDy + "), model (" + ex + ", " + ey + ")";
			assertTrue(p.n >= 15, what);
			// noise 0.1 px per coordinate in each tile: sd of a difference 0.14 px
			final double se = 0.15 / Math.sqrt(p.n);
			assertEquals(ex, p.meanDx, 5 * se + 0.03, what);
			assertEquals(ey, p.meanDy, 5 * se + 0.03, what);
			assertTrue(p.stdDx > 0.08 && p.stdDx < 0.3 && p.stdDy > 0.08 && p.stdDy < 0.3, what);
		}
		assertTrue(largest > 0.5, "the model must make differences large enough to test: " + largest);
	}

	@Test
	void patchesAreProportionalToTheRegionAndOrdered() {
		final PairDifferences d = new PairDifferences("T0T1", new double[] { 10, 299, 301, 1199 }, new double[] { 10,
			10, 900, 1199 }, new double[] { 1, 2, 3, 4 }, new double[] { -1, -2, -3, -4 });
		final List<PatchStatistics.Patch> p = PatchStatistics.compute(Arrays.asList(d), 1200, 1200, 4);
		assertEquals(16, p.size());
		assertEquals(2, p.get(0).n, "both (10,10) and (299,10) fall in the first 300 x 300 patch");
		assertEquals(1.5, p.get(0).meanDx, 1e-12);
		assertEquals(Math.sqrt(0.5), p.get(0).stdDx, 1e-12);
		assertEquals(1, p.get(3 * 4 + 1).n, "(301, 900) is row 3, column 1");
		assertEquals(1, p.get(15).n);
		assertTrue(Double.isNaN(p.get(15).stdDx), "no spread from one match");
		assertEquals(300, p.get(1).x0, 0);
		// a 200 x 100 region gets 50 x 25 patches
		final List<PatchStatistics.Patch> q = PatchStatistics.compute(Arrays.asList(d), 200, 100, 4);
		assertEquals(50, q.get(1).x0, 0);
		assertEquals(25, q.get(4).y0, 0);
	}

	@Test
	void pointsOnAndAHairInsidePatchBoundsLandInTheReportedPatch() {
		final double w = 1000, h = 700; // 1000 / 3 and 700 / 3 are not exact
		final double b1 = 1 * w / 3, b2 = 2 * w / 3, c1 = 1 * h / 3;
		final double[] x = { 0, -0.0, Math.nextDown(b1), b1, Math.nextDown(b2), b2, Math.nextDown(w), w, Double.NaN,
			-Double.MIN_VALUE, 5 };
		final double[] y = { 0, 0, 0, 0, Math.nextDown(c1), c1, Math.nextDown(h), 0, 0, 0, Double.NaN };
		final double[] d = new double[x.length];
		final List<PatchStatistics.Patch> ps = PatchStatistics.compute(Arrays.asList(new PairDifferences("T0T1", x, y,
			d, d)), w, h, 3);
		final int[] expected = new int[9]; // row * 3 + col
		expected[0] = 3; // 0, -0 and nextDown(b1) in row 0
		expected[1] = 1; // b1
		expected[1] += 1; // nextDown(b2), nextDown(c1): row 0, col 1
		expected[3 + 2] = 1; // b2, c1
		expected[6 + 2] = 1; // nextDown(w), nextDown(h); w, NaN, -MIN_VALUE and y NaN in none
		for (final PatchStatistics.Patch p : ps) {
			assertEquals(expected[p.row * 3 + p.col], p.n, "patch " + p.row + "," + p.col);
			for (int i = 0; i < x.length; i++)
				if (x[i] >= p.x0 && x[i] < p.x1 && y[i] >= p.y0 && y[i] < p.y1) assertTrue(p.n > 0);
		}
		// the same bounds as BandRegression's bands
		final List<BandRegression.Band> bands = BandRegression.compute(Arrays.asList(new PairDifferences("T0T1", x, y,
			d, d)), w, h, 3);
		assertEquals(ps.get(1).x0, bands.get(3 + 1).start);
		assertEquals(ps.get(3).y0, bands.get(1).start);
	}
}
