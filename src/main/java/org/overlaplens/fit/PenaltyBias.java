package org.overlaplens.fit;

/**
 * The bias of the smooth field's penalised fit ({@link SmoothField}, issue 28): sigma^2 (J^T J + lambda B)^-1 is
 * the variance of a biased estimator. Linearised, the penalised fit theta_l = (A + P)^-1 J^T y (A = J^T J, P =
 * lambda B on the model block) has E[theta_l] = S theta with S = (A + P)^-1 A = I - K, K = (A + P)^-1 P, and the
 * bias E[theta_l] - theta = -K theta: the penalty shrinks the cubic and higher terms, which on a strong lens are
 * its real curvature, towards zero.
 * <p>
 * theta is unknown; theta = S^-1 E[theta_l] = (I + K + K^2 + ...) E[theta_l], so the bias is
 * -(K + K^2 + K^3 + ...) E[theta_l]. All terms at the fitted theta_l give theta_l minus the unpenalised fit: unbiased,
 * but as noisy as the free polynomial the penalty is there to avoid (on 2x2 montages the stated uncertainty came out
 * up to 13 x the true error). A truncated series is the usual compromise: in a direction the penalty shrinks by the
 * factor s (s = 1: not at all), n terms find 1 - (1 - s)^n of the bias, and their noise grows at most n-fold.
 * The first term alone (the plug-in -K theta_l) finds s of it, two terms left the true error's max up to 5.3 x the
 * stated uncertainty on a strong 2x2; {@link #TERMS} terms find 97% where the penalty at most halves a direction,
 * 67% where it keeps a fifth, and kept the true max within 2.8 x the stated one (docs/method.md, the benchmark).
 */
final class PenaltyBias {

	/** Terms of the series taken (see the class comment). */
	static final int TERMS = 5;
	/** The estimated bias of the model's normalised parameters (model block). */
	final double[] bias;

	private PenaltyBias(final double[] bias) {
		this.bias = bias;
	}

	/**
	 * @param inverse (A + P)^-1 at the fit, at least nm x nm (the model's rows and columns first)
	 * @param penalty P, the model block's nm x nm (nm = its length)
	 * @param theta the penalised fit (model first)
	 */
	static PenaltyBias at(final double[][] inverse, final double[][] penalty, final double[] theta) {
		final int nm = penalty.length;
		// K's model block: P is zero outside it, so K's placement rows never reach the model again
		final double[][] k = new double[nm][nm];
		for (int i = 0; i < nm; i++) for (int j = 0; j < nm; j++) {
			double s = 0;
			for (int c = 0; c < nm; c++) s += inverse[i][c] * penalty[c][j];
			k[i][j] = s;
		}
		final double[] bias = new double[nm];
		double[] term = theta;
		for (int n = 0; n < TERMS; n++) {
			term = times(k, term, nm);
			for (int i = 0; i < nm; i++) bias[i] -= term[i];
		}
		return new PenaltyBias(bias);
	}

	private static double[] times(final double[][] k, final double[] v, final int nm) {
		final double[] out = new double[nm];
		for (int i = 0; i < nm; i++) {
			double s = 0;
			for (int j = 0; j < nm; j++) s += k[i][j] * v[j];
			out[i] = s;
		}
		return out;
	}
}
