package org.overlaplens.fit;

import org.apache.commons.math3.linear.Array2DRowRealMatrix;
import org.apache.commons.math3.linear.EigenDecomposition;
import org.apache.commons.math3.linear.RealMatrix;

/**
 * (J^T J)^-1 and the condition number of a least-squares problem, from its normal matrix J^T J (as
 * {@link NormalEquations} accumulates it match by match: J itself, 4 rows per match, is never stored - for a
 * pool of 20 report-scale layers it would be many GB). Columns are normalised first (so the condition number
 * says how well the data separate the parameters, independent of their units), and the inverse is a
 * pseudo-inverse that drops directions the data do not constrain at all.
 */
final class Covariance {

	/**
	 * (J^T J)^-1 for unit residual variance: all of it (dense layout), or its model block only, the model's
	 * parameters being the first (many tiles, {@link TileGraphNormal#covariance}: the inverse of the Schur
	 * complement, exact; the placements' rows are never formed).
	 */
	final double[][] inverse;
	/** The diagonal of (J^T J)^-1, every parameter. */
	private final double[] variance;
	/** sqrt(lambda_max / lambda_min) of the column-normalised J^T J (the condition number of J). */
	final double condition;

	/** The pieces of a sparse inverse: model block, diagonal, condition number (estimated). */
	Covariance(final double[][] modelBlock, final double[] variance, final double condition) {
		this.inverse = modelBlock;
		this.variance = variance;
		this.condition = condition;
	}

	/** (J^T J)^-1 at (j, j). */
	double variance(final int j) {
		return variance[j];
	}

	/** @param normal J^T J, p x p; only its upper triangle and diagonal are read (it is not changed) */
	Covariance(final double[][] normal) {
		final int p = normal.length;
		final double[][] jtj = new double[p][p];
		for (int a = 0; a < p; a++) for (int b = a; b < p; b++) jtj[a][b] = jtj[b][a] = normal[a][b];
		final double[] d = new double[p];
		for (int a = 0; a < p; a++) d[a] = jtj[a][a] > 0 ? 1 / Math.sqrt(jtj[a][a]) : 0;
		final double[][] m = new double[p][p];
		for (int a = 0; a < p; a++) for (int b = 0; b < p; b++) m[a][b] = jtj[a][b] * d[a] * d[b];
		inverse = new double[p][p];
		variance = new double[p];
		if (p == 0) {
			condition = 1;
			return;
		}
		final EigenDecomposition e = new EigenDecomposition(new Array2DRowRealMatrix(m, false));
		final double[] ev = e.getRealEigenvalues();
		double max = 0, min = Double.POSITIVE_INFINITY;
		for (final double v : ev) {
			max = Math.max(max, v);
			min = Math.min(min, v);
		}
		condition = min > 0 ? Math.sqrt(max / min) : Double.POSITIVE_INFINITY;
		final RealMatrix v = e.getV();
		for (int k = 0; k < p; k++) {
			if (!(ev[k] > 1e-14 * max)) continue;
			for (int a = 0; a < p; a++) {
				final double va = v.getEntry(a, k) / ev[k];
				for (int b = 0; b < p; b++) inverse[a][b] += va * v.getEntry(b, k);
			}
		}
		for (int a = 0; a < p; a++) for (int b = 0; b < p; b++) inverse[a][b] *= d[a] * d[b];
		for (int a = 0; a < p; a++) variance[a] = inverse[a][a];
	}
}
