package org.overlaplens.fit;

import org.overlaplens.OverlapLensException;
import org.overlaplens.util.Cancellation;

/**
 * Levenberg-Marquardt for {@link ReprojectionProblem} on its {@link NormalEquations}: each iteration is one pass
 * over the matches accumulating J^T J and J^T r (a few parameters, 10^5 matches), instead of a QR
 * decomposition of the whole 4n x p Jacobian (which dominated the fit at the report's scale: ~15 s of
 * column-wise passes over 6 x 10^5 rows per solve). Damping is Marquardt's diagonal scaling,
 * (J^T J + mu diag(J^T J)) delta = -J^T r, with Nielsen's update of mu from the gain ratio. The
 * problem's parameters are normalised (model) and in pixels (placements), so J^T J is well enough
 * conditioned for Cholesky; a factorisation that fails only raises the damping. With many tiles J^T J is sparse
 * over the tile graph ({@link TileGraphNormal}: the placements eliminated first, the lens system their Schur
 * complement), so an iteration costs about linearly in the tiles instead of cubically.
 */
final class LevenbergMarquardt {

	static final int MAX_ITERATIONS = 500;
	/** Relative cost reduction (actual and predicted) and gradient orthogonality at which it stops. */
	static final double TOLERANCE = 1e-10;

	private LevenbergMarquardt() {}

	/** The minimiser of the weighted sum of squares of eq (its problem and weights) from theta0. */
	static double[] minimize(final NormalEquations eq, final double[] theta0) {
		final int p = theta0.length;
		// J^T J in the layout the problem's size calls for: dense, or sparse over the tile graph (many tiles)
		NormalMatrix a = eq.matrix(), na = eq.matrix();
		final double[] g = new double[p], delta = new double[p], d = new double[p], ng = new double[p];
		double[] theta = theta0.clone();
		double cost = eq.at(theta, a, g);
		double mu = 1e-3, nu = 2;
		for (int iter = 0; iter < MAX_ITERATIONS; iter++) {
			Cancellation.check(); // a user's stop between iterations (Fiji's cancel)
			double maxDiag = 0;
			for (int j = 0; j < p; j++) maxDiag = Math.max(maxDiag, a.diagonal(j));
			if (!(cost > 0) || maxDiag == 0) return theta;
			// scale of each parameter; a column the data do not touch gets a tiny one (and no step)
			for (int j = 0; j < p; j++) d[j] = Math.max(a.diagonal(j), 1e-30 * maxDiag);
			double ortho = 0;
			for (int j = 0; j < p; j++) ortho = Math.max(ortho, Math.abs(g[j]) / Math.sqrt(d[j] * cost));
			if (ortho <= TOLERANCE) return theta;
			while (true) {
				if (!a.solveDamped(mu, d, g, delta)) {
					mu *= nu;
					nu *= 2;
					if (mu > 1e100) return theta;
					continue;
				}
				// predicted reduction of the linear model: -(2 delta.g + delta' A delta)
				double dg = 0, step = 0, size = 0;
				for (int i = 0; i < p; i++) {
					dg += delta[i] * g[i];
					step += d[i] * delta[i] * delta[i];
					size += d[i] * theta[i] * theta[i];
				}
				final double dad = a.quadratic(delta);
				final double predicted = -(2 * dg + dad);
				final double[] next = new double[p];
				for (int i = 0; i < p; i++) next[i] = theta[i] + delta[i];
				// the normal equations at the trial point in the same pass as its cost: most steps are taken
				final double nextCost = eq.at(next, na, ng);
				final double actual = cost - nextCost;
				if (actual > 0 && Double.isFinite(nextCost)) {
					final double rho = predicted > 0 ? actual / predicted : 1;
					mu *= Math.max(1.0 / 3, 1 - Math.pow(2 * rho - 1, 3));
					nu = 2;
					theta = next;
					final double before = cost;
					cost = nextCost;
					final NormalMatrix swap = a;
					a = na;
					na = swap;
					System.arraycopy(ng, 0, g, 0, p);
					if (actual <= TOLERANCE * before && predicted <= TOLERANCE * before) return theta;
					if (Math.sqrt(step) <= TOLERANCE * Math.sqrt(size)) return theta;
					break;
				}
				// no decrease: a smaller, more gradient-like step; stop when even that cannot move theta
				if (Math.sqrt(step) <= 1e-3 * TOLERANCE * Math.sqrt(size) || mu > 1e100) return theta;
				mu *= nu;
				nu *= 2;
			}
		}
		throw new OverlapLensException(OverlapLensException.Kind.NOT_CONVERGED, "the " + eq.problem.template.type() +
			" fit did not converge (" + MAX_ITERATIONS +
			" Levenberg-Marquardt iterations)");
	}

	/**
	 * Solves m x = -g by Cholesky (m symmetric, upper triangle used, overwritten by the factor). False when m
	 * is not numerically positive definite. Kept instead of commons-math3's CholeskyDecomposition: that one sums
	 * in another order, which moves result.json's K by ~1e-14 relative and the held-out rms by ~1e-9.
	 */
	static boolean solveCholesky(final double[][] m, final double[] g, final double[] x) {
		final int p = g.length;
		// upper factor U with U' U = m, stored in m's upper triangle
		for (int i = 0; i < p; i++) {
			double s = m[i][i];
			for (int k = 0; k < i; k++) s -= m[k][i] * m[k][i];
			if (!(s > 0)) return false;
			final double uii = Math.sqrt(s);
			m[i][i] = uii;
			for (int j = i + 1; j < p; j++) {
				double t = m[i][j];
				for (int k = 0; k < i; k++) t -= m[k][i] * m[k][j];
				m[i][j] = t / uii;
			}
		}
		// U' y = -g, then U x = y
		for (int i = 0; i < p; i++) {
			double s = -g[i];
			for (int k = 0; k < i; k++) s -= m[k][i] * x[k];
			x[i] = s / m[i][i];
		}
		for (int i = p - 1; i >= 0; i--) {
			double s = x[i];
			for (int k = i + 1; k < p; k++) s -= m[i][k] * x[k];
			x[i] = s / m[i][i];
		}
		return true;
	}
}
