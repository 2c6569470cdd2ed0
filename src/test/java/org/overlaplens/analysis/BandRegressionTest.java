package org.overlaplens.analysis;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.List;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

class BandRegressionTest {

	private static FourWayFixture f;

	@BeforeAll
	static void data() {
		f = new FourWayFixture(42);
	}

	/** Least-squares line of the model's noise-free difference over a band (a dense uniform grid in it). */
	private static double[] predictedLine(final int a, final int b, final BandRegression.Band band) {
		final boolean horizontal = band.direction.equals(BandRegression.HORIZONTAL);
		final double along = horizontal ? f.width() : f.height();
		double sx = 0, sy = 0, sxx = 0, sxy = 0;
		int n = 0;
		for (int i = 0; i < 60; i++)
			for (int j = 0; j < 8; j++) {
				final double pos = (i + 0.5) * along / 60, across = band.start + (j + 0.5) * (band.end - band.start) / 8;
				final double[] d = horizontal ? f.predicted(a, b, pos, across) : f.predicted(a, b, across, pos);
				final double v = horizontal ? d[0] : d[1];
				sx += pos;
				sy += v;
				sxx += pos * pos;
				sxy += pos * v;
				n++;
			}
		final double slope = (sxy - sx * sy / n) / (sxx - sx * sx / n);
		return new double[] { slope, (sy - slope * sx) / n };
	}

	@Test
	void slopesAndInterceptsAreWhatTheKnownModelPredicts() {
		final List<BandRegression.Band> bands = BandRegression.compute(f.differences, f.width(), f.height(), 4);
		assertEquals(6 * 4 * 2, bands.size());
		int significant = 0;
		for (final BandRegression.Band b : bands) {
			final int[] t = FourWayFixture.tilesOf(b.pair);
			final double[] want = predictedLine(t[0], t[1], b);
			final String what = b.pair + " " + b.direction + " [" + b.start + "," + b.end + "): n " + b.n + ", slope " +
				b.slope + " +- " + b.slopeStdError + ", intercept " + b.intercept + "; model " + want[0] + ", " + want[1];
			assertTrue(b.n > 100, what);
			assertEquals(want[0], b.slope, 4.5 * b.slopeStdError + 1e-4, what);
			assertEquals(want[1], b.intercept, 0.12, what);
			if (Math.abs(want[0]) > 5 * b.slopeStdError) {
				significant++;
				assertEquals(Math.signum(want[0]), Math.signum(b.slope), what);
			}
		}
		// the off-centre model tilts dx against x in the tall overlap clearly
		assertTrue(significant >= 8, significant + " bands with a clear slope");
		final BandRegression.Band t0t1 = bands.get(0);
		assertEquals("T0T1", t0t1.pair);
		assertTrue(Math.abs(predictedLine(0, 1, t0t1)[0]) > 5 * t0t1.slopeStdError, "T0T1 slope clearly non-zero");
	}

	@Test
	void exactLinesAreRecoveredInEachBand() {
		// dx = 0.01 x + 2 in rows [0, 50), dx = -0.02 x in rows [50, 100); dy = 0.5 y - 1 everywhere
		final int n = 400;
		final double[] x = new double[n], y = new double[n], dx = new double[n], dy = new double[n];
		for (int i = 0; i < n; i++) {
			x[i] = (i * 37) % 200;
			y[i] = (i * 53) % 100 + 0.5;
			dx[i] = y[i] < 50 ? 0.01 * x[i] + 2 : -0.02 * x[i];
			dy[i] = 0.5 * y[i] - 1;
		}
		final List<BandRegression.Band> b = BandRegression.compute(Arrays.asList(new PairDifferences("T1T2", x, y, dx,
			dy)), 200, 100, 2);
		assertEquals(4, b.size());
		assertEquals(BandRegression.HORIZONTAL, b.get(0).direction);
		assertEquals(0, b.get(0).start, 0);
		assertEquals(50, b.get(0).end, 0);
		assertEquals(0.01, b.get(0).slope, 1e-12);
		assertEquals(2, b.get(0).intercept, 1e-10);
		assertEquals(1, b.get(0).r2, 1e-12);
		assertEquals(-0.02, b.get(1).slope, 1e-12);
		assertEquals(BandRegression.VERTICAL, b.get(2).direction);
		assertEquals(100, b.get(2).end, 0, "columns [0, 100) of a 200 px wide region");
		assertEquals(0.5, b.get(2).slope, 1e-12);
		assertEquals(-1, b.get(3).intercept, 1e-10);
		assertEquals(b.get(2).n + b.get(3).n, n);
	}

	@Test
	void samplesOnAndAHairInsideBandBoundsCountInTheirBand() {
		final double h = 700, b1 = 700.0 / 3;
		final double[] y = { -0.0, Math.nextDown(b1), b1, Math.nextDown(h), h, Double.NaN, -Double.MIN_VALUE };
		final double[] x = { 1, 2, 3, 4, 5, 6, 7 }, d = new double[y.length];
		final List<BandRegression.Band> bands = BandRegression.compute(Arrays.asList(new PairDifferences("T0T1", x, y,
			d, d)), 1000, h, 3);
		assertEquals(2, bands.get(0).n, "-0 and nextDown(b1)");
		assertEquals(1, bands.get(1).n, "b1");
		assertEquals(1, bands.get(2).n, "nextDown(h); h, NaN and -MIN_VALUE in none");
		assertEquals(b1, bands.get(1).start);
		assertEquals(h, bands.get(2).end);
	}
}
