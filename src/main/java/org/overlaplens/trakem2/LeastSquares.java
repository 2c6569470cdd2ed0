package org.overlaplens.trakem2;

/**
 * Dense linear least squares min ||A x - b|| by Householder QR (no normal equations, so the condition
 * number enters once, not squared). Small problems only: the NonLinearTransform fit has L <= 231 columns.
 * Kept instead of commons-math3's QRDecomposition: that one gives other last bits (0 of 42 coefficients equal
 * for a degree-5 fit, at most 2.3e-14 px apart over the tile), which would change every corrected.xml written.
 */
final class LeastSquares {

	private LeastSquares() {}

	/**
	 * @param a n x m design matrix, rows are observations (overwritten)
	 * @param b n x k right-hand sides (overwritten)
	 * @return m x k solution
	 * @throws IllegalArgumentException when A is rank deficient
	 */
	static double[][] solve(final double[][] a, final double[][] b) {
		final int n = a.length, m = a[0].length, k = b[0].length;
		if (n < m) throw new IllegalArgumentException("fewer observations than unknowns");
		final double[] diag = new double[m];
		for (int j = 0; j < m; j++) {
			double norm = 0;
			for (int i = j; i < n; i++) norm = Math.hypot(norm, a[i][j]);
			if (norm == 0) throw new IllegalArgumentException("rank deficient design matrix (column " + j + ")");
			if (a[j][j] > 0) norm = -norm;
			// Householder vector v = a[j..n-1][j] - norm e_j, stored in place, scaled so v_j = a_jj - norm.
			for (int i = j; i < n; i++) a[i][j] /= -norm;
			a[j][j] += 1;
			for (int c = j + 1; c < m; c++) reflect(a, j, n, a, c);
			for (int c = 0; c < k; c++) reflect(a, j, n, b, c);
			diag[j] = norm;
		}
		final double scale = Math.abs(diag[0]);
		final double[][] x = new double[m][k];
		for (int c = 0; c < k; c++) {
			for (int j = m - 1; j >= 0; j--) {
				if (Math.abs(diag[j]) < 1e-14 * scale)
					throw new IllegalArgumentException("rank deficient design matrix (column " + j + ")");
				double s = b[j][c];
				for (int q = j + 1; q < m; q++) s -= a[j][q] * x[q][c];
				x[j][c] = s / diag[j];
			}
		}
		return x;
	}

	/** Applies the j-th reflection (vector in column j of h, rows j..n-1) to column c of t. */
	private static void reflect(final double[][] h, final int j, final int n, final double[][] t, final int c) {
		double s = 0;
		for (int i = j; i < n; i++) s += h[i][j] * t[i][c];
		s = -s / h[j][j];
		for (int i = j; i < n; i++) t[i][c] += s * h[i][j];
	}
}
