package org.overlaplens.model;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.overlaplens.model.PointMap;

class FieldErrorTest {

	/** x_u = x + a quadratic bulge eps ((x - 500)^2 / 1000, (y - 400)^2 / 1000). */
	static PointMap bulge(final double eps) {
		return (x, y, out) -> {
			out[0] = x + eps * (x - 500) * (x - 500) / 1000;
			out[1] = y + eps * (y - 400) * (y - 400) / 1000;
		};
	}

	/** The same map plus an affine displacement (scale, shear, shift) of the point. */
	static PointMap withAffine(final PointMap m) {
		return (x, y, out) -> {
			m.apply(x, y, out);
			out[0] += 0.002 * x + 0.003 * y + 17.5;
			out[1] += -0.001 * x - 0.002 * y - 4.25;
		};
	}

	@Test
	void affineFitRecoversAnExactAffineOnALargeTile() {
		final double[][] p = FieldError.grid(12288, 9000, 41);
		final double[][] v = new double[p.length][];
		for (int i = 0; i < p.length; i++)
			v[i] = new double[] { 1.5 * p[i][0] - 0.25 * p[i][1] + 300, 0.125 * p[i][0] + 0.75 * p[i][1] - 7 };
		final double[][] a = FieldError.affineFit(p, v);
		final double[] want = { 1.5, -0.25, 300, 0.125, 0.75, -7 };
		for (int k = 0; k < 6; k++) assertEquals(want[k], a[k / 3][k % 3], 1e-9 * Math.max(1, Math.abs(want[k])));
	}

	/** The displacement's affine: the identity plus an affine gives that affine; adding a bulge changes it. */
	@Test
	void displacementAffineIsTheAffinePartOfMapMinusIdentity() {
		final PointMap identity = (x, y, out) -> {
			out[0] = x;
			out[1] = y;
		};
		final double[][] a = FieldError.displacementAffine(withAffine(identity), 1000, 800, 21);
		final double[] want = { 0.002, 0.003, 17.5, -0.001, -0.002, -4.25 };
		for (int k = 0; k < 6; k++) assertEquals(want[k], a[k / 3][k % 3], 1e-9);
		final double[][] b = FieldError.displacementAffine(withAffine(bulge(1)), 1000, 800, 21);
		assertTrue(Math.abs(b[0][2] - 17.5) > 1e-3, "the bulge has an affine part of its own: " + b[0][2]);
	}

	@Test
	void aCorrectionThatIsTheTruthUpToAnAffineHasNoError() {
		final PointMap truth = bulge(1);
		assertEquals(0, FieldError.of(truth, truth, 1000, 800).rms, 0);
		final FieldError e = FieldError.of(withAffine(truth), truth, 1000, 800);
		assertEquals(0, e.rms, 1e-9);
		assertEquals(0, e.max, 1e-9);
		assertEquals(41, e.grid);
	}

	@Test
	void theErrorIsTheNonAffinePartAndGrowsLinearlyWithIt() {
		final PointMap identity = (x, y, out) -> {
			out[0] = x;
			out[1] = y;
		};
		final FieldError one = FieldError.of(identity, bulge(1), 1000, 800), two = FieldError.of(identity, bulge(2), 1000, 800);
		assertTrue(one.rms > 1 && one.rms < 100, "a bulge of up to 250 px leaves tens of px modulo affine: " + one.rms);
		assertEquals(2 * one.rms, two.rms, 1e-9 * two.rms);
		assertEquals(2 * one.max, two.max, 1e-9 * two.max);
		assertTrue(one.max >= one.rms);
		// an affine on the correction's side changes nothing; nor does swapping correction and truth
		assertEquals(one.rms, FieldError.of(withAffine(identity), bulge(1), 1000, 800).rms, 1e-9);
		assertEquals(one.rms, FieldError.of(bulge(1), identity, 1000, 800).rms, 1e-9);
	}

	@Test
	void aQuadraticLeavesItsKnownResidualModuloAffine() {
		// x_u = x + (x - c)^2 / w on [0, w-1] sampled at n points: the residual of t^2 after its best line
		// on n equispaced points of [0, 1] is known in closed form; check against a direct 1-D fit
		final int w = 1001, n = 41;
		final PointMap field = (x, y, out) -> {
			out[0] = x + x * x / w;
			out[1] = y;
		};
		final PointMap identity = (x, y, out) -> {
			out[0] = x;
			out[1] = y;
		};
		double sx = 0, sxx = 0, sv = 0, sxv = 0;
		final double[] v = new double[n], t = new double[n];
		for (int k = 0; k < n; k++) {
			t[k] = (w - 1) * (double) k / (n - 1);
			v[k] = t[k] * t[k] / w;
			sx += t[k];
			sxx += t[k] * t[k];
			sv += v[k];
			sxv += t[k] * v[k];
		}
		final double slope = (n * sxv - sx * sv) / (n * sxx - sx * sx), icpt = (sv - slope * sx) / n;
		double ss = 0;
		for (int k = 0; k < n; k++) ss += (v[k] - slope * t[k] - icpt) * (v[k] - slope * t[k] - icpt);
		assertEquals(Math.sqrt(ss / n), FieldError.of(identity, field, w, 500).rms, 1e-9);
	}
}
