package org.overlaplens.model;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

class BendingEnergyTest {

	static final int W = 1280, H = 1080;

	/** A degree-5 polynomial with random coefficients of order 1e-3. */
	static PolynomialModel random(final int degree, final long seed) {
		final PolynomialModel id = PolynomialModel.identity(W, H, degree);
		final SplittableRandom r = new SplittableRandom(seed);
		final double[] p = new double[id.parameterCount()];
		for (int i = 0; i < p.length; i++) p[i] = 1e-3 * (2 * r.nextDouble() - 1);
		return (PolynomialModel) id.withParameters(p);
	}

	/** The normalised displacement component c (0: x, 1: y) at normalised (X, Y), through apply. */
	static double u(final PolynomialModel m, final int c, final double x, final double y) {
		final double r = 0.5 * W;
		final double[] out = new double[2];
		m.apply(0.5 * W + r * x, 0.5 * H + r * y, out);
		return c == 0 ? (out[0] - 0.5 * W) / r - x : (out[1] - 0.5 * H) / r - y;
	}

	/** d^m u / dX^k dY^(m-k) by central differences of step h (m = 2 or 3). */
	static double derivative(final PolynomialModel m, final int c, final double x, final double y, final int k,
		final int l, final double h)
	{
		if (k > 0) return (derivative(m, c, x + h, y, k - 1, l, h) - derivative(m, c, x - h, y, k - 1, l, h)) / (2 * h);
		if (l > 0) return (derivative(m, c, x, y + h, k, l - 1, h) - derivative(m, c, x, y - h, k, l - 1, h)) / (2 * h);
		return u(m, c, x, y);
	}

	/** The semi-norm of order m by composite Simpson quadrature over the tile of finite-difference derivatives. */
	static double quadrature(final PolynomialModel m, final int order, final double h) {
		final int n = 120;
		final double ax = 1, ay = (double) H / W;
		double sum = 0;
		for (int i = 0; i <= n; i++) for (int j = 0; j <= n; j++) {
			final double x = -ax + 2 * ax * i / n, y = -ay + 2 * ay * j / n;
			final double w = simpson(i, n) * simpson(j, n);
			double f = 0;
			for (int c = 0; c < 2; c++) for (int k = 0; k <= order; k++) {
				final double d = derivative(m, c, x, y, k, order - k, h);
				f += binomial(order, k) * d * d;
			}
			sum += w * f;
		}
		return sum * (2 * ax / n / 3) * (2 * ay / n / 3);
	}

	private static double simpson(final int i, final int n) {
		return i == 0 || i == n ? 1 : i % 2 == 1 ? 4 : 2;
	}

	private static double binomial(final int m, final int k) {
		return m == 2 ? (k == 1 ? 2 : 1) : (k == 0 || k == 3 ? 1 : 3);
	}

	@Test
	void theThinPlateEnergyEqualsItsQuadratureOverTheTile() {
		final PolynomialModel m = random(5, 1);
		final double e = BendingEnergy.of(m), q = quadrature(m, 2, 1e-3);
		assertTrue(e > 0);
		assertEquals(q, e, 1e-5 * q);
	}

	@Test
	void theThirdOrderEnergyEqualsItsQuadratureAndIgnoresQuadratics() {
		final PolynomialModel m = random(5, 2);
		final double[][] b = BendingEnergy.matrix(m, 3);
		final double e = form(b, m.parameters()), q = quadrature(m, 3, 1e-2);
		assertEquals(q, e, 1e-3 * q);
		// degree-2 terms (the first three of each component) have no third derivatives
		final double[] p = m.parameters();
		final int n = PolynomialModel.termCount(5);
		for (int t = 3; t < n; t++) {
			p[t] = 0;
			p[t + n] = 0;
		}
		assertEquals(0, form(b, p), 0, "a quadratic field has no third-order energy");
		assertTrue(BendingEnergy.of((PolynomialModel) m.withParameters(p)) > 0, "but it bends");
	}

	@Test
	void theMatrixIsSymmetricPositiveSemiDefiniteAndBlockDiagonal() {
		final PolynomialModel m = random(4, 3);
		final double[][] b = BendingEnergy.matrix(m);
		final int n = PolynomialModel.termCount(4);
		for (int i = 0; i < b.length; i++) for (int j = 0; j < b.length; j++) {
			assertEquals(b[i][j], b[j][i], 0);
			if (i < n != j < n) assertEquals(0, b[i][j], 0, "the components do not mix");
		}
		final SplittableRandom r = new SplittableRandom(4);
		for (int k = 0; k < 50; k++) {
			final double[] c = new double[b.length];
			for (int i = 0; i < c.length; i++) c[i] = r.nextDouble() - 0.5;
			assertTrue(form(b, c) >= 0);
		}
	}

	static double form(final double[][] b, final double[] c) {
		double e = 0;
		for (int i = 0; i < c.length; i++) for (int j = 0; j < c.length; j++) e += c[i] * b[i][j] * c[j];
		return e;
	}
}
