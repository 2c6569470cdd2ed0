package org.overlaplens.model;

/**
 * The bending energy of a {@link PolynomialModel}'s displacement over the whole tile, as a quadratic form of its
 * coefficients: E(c) = c^T B c = sum over the two components U of the integral over the tile rectangle of the
 * squared derivatives of one order with their binomial weights; order 2 is the thin plate's U_XX^2 + 2 U_XY^2 +
 * U_YY^2, order 3 (what fit/SmoothField uses) U_XXX^2 + 3 U_XXY^2 + 3 U_XYY^2 + U_YYY^2. Both are taken in the
 * model's normalised coordinates (X = (x - w/2) / R, Y = (y - h/2) / R, R = w/2, so the tile is [-1, 1] x
 * [-h/w, h/w]) and normalised displacement (the parameters themselves, px / R). Order k vanishes exactly on
 * fields of degree below k (order 2: affine fields, which a lens correction is defined up to), and penalises
 * bending where no match constrains it as much as where matches do: the tile's interior, never
 * seen in the overlaps, is then as smooth as the data allow (issue 15's smooth regularised field).
 * <p>
 * For monomials the integrals are exact: the integral of X^a Y^b over the symmetric rectangle is
 * (2 ax^(a+1) / (a+1)) (2 ay^(b+1) / (b+1)) for even a and b, and 0 otherwise.
 */
public final class BendingEnergy {

	private BendingEnergy() {}

	/**
	 * B over the model's parameter vector (x coefficients, then y coefficients, in {@link PolynomialModel}'s
	 * term order): symmetric, positive semi-definite, block diagonal (the two components do not mix).
	 */
	public static double[][] matrix(final PolynomialModel model) {
		return matrix(model, 2);
	}

	/**
	 * The same for the semi-norm of order m: the integral of sum_k C(m, k) (d^m U / dX^k dY^(m-k))^2, which
	 * vanishes on polynomials of degree below m (m = 2: the thin-plate bending energy above).
	 */
	public static double[][] matrix(final PolynomialModel model, final int order) {
		if (order < 1) throw new IllegalArgumentException("order must be at least 1");
		final int d = model.degree(), n = PolynomialModel.termCount(d);
		final int[] ex = new int[n], ey = new int[n];
		for (int s = 2, t = 0; s <= d; s++) for (int j = 0; j <= s; j++, t++) {
			ex[t] = s - j;
			ey[t] = j;
		}
		final double ax = 0.5 * model.width / (0.5 * model.width), ay = 0.5 * model.height / (0.5 * model.width);
		final double[][] b = new double[2 * n][2 * n];
		for (int t = 0; t < n; t++) for (int u = 0; u < n; u++) {
			// d^m / dX^k dY^(m-k) of X^i Y^j: i!/(i-k)! j!/(j-m+k)! X^(i-k) Y^(j-m+k)
			double v = 0;
			for (int k = 0; k <= order; k++) {
				final int l = order - k;
				final double ft = falling(ex[t], k) * falling(ey[t], l), fu = falling(ex[u], k) * falling(ey[u], l);
				if (ft == 0 || fu == 0) continue;
				v += binomial(order, k) * ft * fu * moment(ex[t] + ex[u] - 2 * k, ey[t] + ey[u] - 2 * l, ax, ay);
			}
			b[t][u] = v;
			b[t + n][u + n] = v;
		}
		return b;
	}

	/** i (i-1) ... (i-k+1); 0 when k > i. */
	private static double falling(final int i, final int k) {
		double f = 1;
		for (int q = 0; q < k; q++) f *= i - q;
		return f;
	}

	private static double binomial(final int m, final int k) {
		double c = 1;
		for (int q = 1; q <= k; q++) c = c * (m - k + q) / q;
		return c;
	}

	/** The energy c^T B c of a model's own parameters. */
	public static double of(final PolynomialModel model) {
		final double[][] b = matrix(model);
		final double[] c = model.parameters();
		double e = 0;
		for (int a = 0; a < c.length; a++) for (int k = 0; k < c.length; k++) e += c[a] * b[a][k] * c[k];
		return e;
	}

	/** The integral of X^a Y^b over [-ax, ax] x [-ay, ay]. */
	static double moment(final int a, final int b, final double ax, final double ay) {
		if (a % 2 != 0 || b % 2 != 0) return 0;
		return 2 * Math.pow(ax, a + 1) / (a + 1) * 2 * Math.pow(ay, b + 1) / (b + 1);
	}
}
