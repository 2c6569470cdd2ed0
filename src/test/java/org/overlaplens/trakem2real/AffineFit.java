package org.overlaplens.trakem2real;

import java.util.List;

import org.apache.commons.math3.linear.Array2DRowRealMatrix;
import org.apache.commons.math3.linear.ArrayRealVector;
import org.apache.commons.math3.linear.QRDecomposition;
import org.apache.commons.math3.linear.RealVector;

/** Points {@code to} against the least-squares affine image of {@code from}. */
final class AffineFit {

	private AffineFit() {}

	/** The largest distance. */
	static double residual(final List<double[]> from, final List<double[]> to) {
		return distances(from, to)[1];
	}

	/** The mean and the largest distance. */
	static double[] distances(final List<double[]> from, final List<double[]> to) {
		final int n = from.size();
		final Array2DRowRealMatrix a = new Array2DRowRealMatrix(n, 3);
		for (int i = 0; i < n; i++) {
			a.setEntry(i, 0, from.get(i)[0]);
			a.setEntry(i, 1, from.get(i)[1]);
			a.setEntry(i, 2, 1);
		}
		final QRDecomposition qr = new QRDecomposition(a);
		final double[][] fitted = new double[2][];
		for (int c = 0; c < 2; c++) {
			final ArrayRealVector b = new ArrayRealVector(n);
			for (int i = 0; i < n; i++) b.setEntry(i, to.get(i)[c]);
			final RealVector coefficients = qr.getSolver().solve(b);
			fitted[c] = a.operate(coefficients).toArray();
		}
		double worst = 0, sum = 0;
		for (int i = 0; i < n; i++) {
			final double d = Math.hypot(fitted[0][i] - to.get(i)[0], fitted[1][i] - to.get(i)[1]);
			worst = Math.max(worst, d);
			sum += d;
		}
		return new double[] { sum / n, worst };
	}
}
