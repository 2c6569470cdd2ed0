package org.overlaplens.fit;

/**
 * J^T J of a {@link ReprojectionProblem} as {@link LevenbergMarquardt} uses it, indexed by the problem's
 * parameters (the model's, then the tiles' placements). {@link NormalEquations} fills it. Two layouts: {@link Dense}
 * (p x p, upper triangle: a few tiles, the bits of every earlier release) and {@link TileGraphNormal} (the
 * placements block-sparse over the tile graph, the model dense: hundreds of tiles, cost linear in them).
 */
interface NormalMatrix {

	/** The diagonal entry of parameter j. */
	double diagonal(int j);

	/** Solves (A + mu diag(d)) x = -g; false when that is not numerically positive definite. A is not changed. */
	boolean solveDamped(double mu, double[] d, double[] g, double[] x);

	/** x^T A x. */
	double quadratic(double[] x);

	/** The dense layout: the upper triangle and diagonal of a p x p array (the lower one is never read). */
	final class Dense implements NormalMatrix {

		final double[][] a;
		/** The damped copy that {@link LevenbergMarquardt#solveCholesky} overwrites by its factor. */
		private double[][] m;

		Dense(final int p) {
			a = new double[p][p];
		}

		@Override
		public double diagonal(final int j) {
			return a[j][j];
		}

		@Override
		public boolean solveDamped(final double mu, final double[] d, final double[] g, final double[] x) {
			final int p = g.length;
			if (m == null) m = new double[p][p];
			for (int i = 0; i < p; i++) {
				for (int j = i; j < p; j++) m[i][j] = a[i][j];
				m[i][i] += mu * d[i];
			}
			return LevenbergMarquardt.solveCholesky(m, g, x);
		}

		@Override
		public double quadratic(final double[] x) {
			final int p = x.length;
			double q = 0;
			for (int i = 0; i < p; i++) {
				double ad = a[i][i] * x[i];
				for (int j = 0; j < i; j++) ad += a[j][i] * x[j];
				for (int j = i + 1; j < p; j++) ad += a[i][j] * x[j];
				q += x[i] * ad;
			}
			return q;
		}
	}
}
