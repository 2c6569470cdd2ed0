package org.overlaplens.fit;

import java.util.SplittableRandom;

/**
 * The condition number sqrt(lambda_max / lambda_min) of a column-normalised normal matrix D A D (D = diag(A)^-1/2)
 * held as an {@link EnvelopeMatrix}, where an eigendecomposition (p^3) is out of reach: lambda_max by power
 * iteration on D A D, lambda_min by inverse iteration with A's Cholesky factor ((D A D)^-1 = D^-1 A^-1 D^-1), each
 * from a seeded start until its Rayleigh quotient settles to 1e-4. Both quotients err inwards, so the estimate
 * is at most the true number and within a few per cent of it: enough for the "badly conditioned" warning
 * (10^8) and for result.json's figure, which the dense layout gives exactly.
 */
final class ConditionEstimate {

	static final int MAX_ITERATIONS = 300;
	static final double TOLERANCE = 1e-4;

	private ConditionEstimate() {}

	/** @param a the matrix; l its Cholesky factor (same structure) */
	static double of(final EnvelopeMatrix a, final EnvelopeMatrix l) {
		final int n = a.size;
		if (n == 0) return 1;
		final double[] d = new double[n];
		for (int i = 0; i < n; i++) {
			final double v = a.get(i, i);
			d[i] = v > 0 ? 1 / Math.sqrt(v) : 0;
		}
		final double max = rayleigh(n, 7, x -> {
			final double[] y = new double[n], t = new double[n];
			for (int i = 0; i < n; i++) t[i] = d[i] * x[i];
			a.multiply(t, y);
			for (int i = 0; i < n; i++) y[i] *= d[i];
			return y;
		});
		final double inverseMax = rayleigh(n, 11, x -> {
			final double[] y = new double[n];
			for (int i = 0; i < n; i++) y[i] = x[i] / d[i];
			l.solve(y, y);
			for (int i = 0; i < n; i++) y[i] /= d[i];
			return y;
		});
		return inverseMax > 0 && max > 0 ? Math.sqrt(max * inverseMax) : Double.POSITIVE_INFINITY;
	}

	/** The largest eigenvalue of a symmetric positive operator, by power iteration from a seeded start. */
	private static double rayleigh(final int n, final long seed, final java.util.function.UnaryOperator<double[]> op) {
		final SplittableRandom rnd = new SplittableRandom(seed);
		double[] x = new double[n];
		for (int i = 0; i < n; i++) x[i] = 1 + rnd.nextDouble();
		normalise(x);
		double lambda = 0;
		for (int it = 0; it < MAX_ITERATIONS; it++) {
			final double[] y = op.apply(x);
			double q = 0;
			for (int i = 0; i < n; i++) q += x[i] * y[i];
			final double before = lambda;
			lambda = q;
			if (!(normalise(y) > 0)) return lambda;
			x = y;
			if (it > 2 && Math.abs(lambda - before) <= TOLERANCE * Math.abs(lambda)) break;
		}
		return lambda;
	}

	private static double normalise(final double[] x) {
		double s = 0;
		for (final double v : x) s += v * v;
		s = Math.sqrt(s);
		if (s > 0) for (int i = 0; i < x.length; i++) x[i] /= s;
		return s;
	}
}
