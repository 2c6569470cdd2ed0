package org.overlaplens.trakem2;

import org.overlaplens.model.PointMap;

/**
 * Fits a degree-d {@link NonLinearTransform} to any point map over a w x h tile by least squares on a
 * dense grid (Chebyshev-Lobatto nodes, denser near the edges where polynomial fits err most) and
 * measures the largest error over the tile on a finer grid. Used to write a division model (eq. 1-2 of
 * the report, which is rational and not a polynomial) into TrakEM2.
 */
public final class NonLinearTransformFit {

	private NonLinearTransformFit() {}

	/** A fitted transform and how far it is from the map it approximates. */
	public static final class Result {
		public final NonLinearTransform transform;
		/** Largest |fit - map| (Euclidean, pixels) over the tile [0, w] x [0, h]. */
		public final double maxErrorPx;
		/** Root mean square of the same error over the evaluation grid. */
		public final double rmsErrorPx;

		Result(final NonLinearTransform transform, final double maxErrorPx, final double rmsErrorPx) {
			this.transform = transform;
			this.maxErrorPx = maxErrorPx;
			this.rmsErrorPx = rmsErrorPx;
		}
	}

	/** Grid points per axis for the fit and for the error check. */
	private static final int EVAL_POINTS = 257;

	public static Result fit(final PointMap map, final int width, final int height, final int degree) {
		if (width < 2 || height < 2) throw new IllegalArgumentException("tile must be at least 2 x 2 pixels");
		if (degree < 1 || degree > 12) throw new IllegalArgumentException("degree must be 1..12");
		final int l = NonLinearTransform.featureCount(degree);
		final int nAxis = Math.max(64, 6 * (degree + 1));
		final double[] xs = chebyshevLobatto(0, width, nAxis), ys = chebyshevLobatto(0, height, nAxis);
		final int n = nAxis * nAxis;

		// Monomials and their mean / standard deviation over the fit grid (TrakEM2's normalisation).
		final double[][] mono = new double[n][l - 1];
		final double[][] disp = new double[n][2];
		final double[] out = new double[2];
		int r = 0;
		for (final double y : ys) for (final double x : xs) {
			NonLinearTransform.monomials(degree, x, y, mono[r]);
			map.apply(x, y, out);
			// Fit the displacement, not the map: it is small, so rounding in the fit stays far below 1e-6 px.
			disp[r][0] = out[0] - x;
			disp[r][1] = out[1] - y;
			r++;
		}
		final double[] mean = new double[l], std = new double[l];
		for (int k = 0; k < l - 1; k++) {
			double s = 0;
			for (int i = 0; i < n; i++) s += mono[i][k];
			mean[k] = s / n;
			double v = 0;
			for (int i = 0; i < n; i++) v += (mono[i][k] - mean[k]) * (mono[i][k] - mean[k]);
			std[k] = Math.sqrt(v / n);
		}
		mean[l - 1] = 0;
		std[l - 1] = 0; // unused for the constant feature; TrakEM2 writes 0.0 there too
		final double[][] a = new double[n][l];
		for (int i = 0; i < n; i++) {
			for (int k = 0; k < l - 1; k++) a[i][k] = (mono[i][k] - mean[k]) / std[k];
			a[i][l - 1] = NonLinearTransform.CONSTANT_FEATURE;
		}
		final double[][] beta = LeastSquares.solve(a, disp);
		// Add the identity exactly: x = std_x f_x + mean_x, and feature 0 is x, feature 1 is y.
		beta[0][0] += std[0];
		beta[1][1] += std[1];
		beta[l - 1][0] += mean[0] / NonLinearTransform.CONSTANT_FEATURE;
		beta[l - 1][1] += mean[1] / NonLinearTransform.CONSTANT_FEATURE;
		final NonLinearTransform t = new NonLinearTransform(degree, beta, mean, std, width, height);
		final double[] err = error(t, map, width, height);
		return new Result(t, err[0], err[1]);
	}

	/** {max, rms} of |t - map| on an even grid over [0, w] x [0, h], edges and corners included. */
	public static double[] error(final PointMap t, final PointMap map, final int width, final int height) {
		final double[] a = new double[2], b = new double[2];
		double max = 0, sum = 0;
		for (int j = 0; j < EVAL_POINTS; j++) {
			final double y = height * (double) j / (EVAL_POINTS - 1);
			for (int i = 0; i < EVAL_POINTS; i++) {
				final double x = width * (double) i / (EVAL_POINTS - 1);
				t.apply(x, y, a);
				map.apply(x, y, b);
				final double e = Math.hypot(a[0] - b[0], a[1] - b[1]);
				if (!(e <= max)) max = e; // NaN propagates as a failure
				sum += e * e;
			}
		}
		return new double[] { max, Math.sqrt(sum / (EVAL_POINTS * EVAL_POINTS)) };
	}

	static double[] chebyshevLobatto(final double lo, final double hi, final int n) {
		final double[] p = new double[n];
		for (int i = 0; i < n; i++)
			p[i] = lo + (hi - lo) * 0.5 * (1 - Math.cos(Math.PI * i / (n - 1)));
		p[0] = lo;
		p[n - 1] = hi;
		return p;
	}
}
