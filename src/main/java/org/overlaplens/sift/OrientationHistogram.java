package org.overlaplens.sift;

/**
 * Lowe's dominant orientations: a 36-bin histogram of gradient directions around a keypoint, weighted
 * by magnitude and a Gaussian of 1.5 sigma, smoothed, every local peak of at least 0.8 of the maximum
 * giving one orientation (interpolated by a parabola). One instance per thread (it keeps scratch).
 */
final class OrientationHistogram {

	static final int BINS = 36;
	private static final double PEAK_RATIO = 0.8, SIGMA_FACTOR = 1.5;
	static final double RADIUS_FACTOR = 3 * SIGMA_FACTOR;

	private final float[] raw = new float[BINS + 4], smooth = new float[BINS];
	private float[] weight = new float[64];

	/** Writes the orientations (radians in [-pi, pi)) to out; returns how many. */
	int assign(final GradientField g, final Keypoint k, final double[] out) {
		final double sigma = SIGMA_FACTOR * k.sigma;
		// no wider than the field (a huge sigma overflowed the int, and the window is clipped to the field anyway)
		final int r = (int) Math.min(Math.round(RADIUS_FACTOR * k.sigma), g.width + g.height);
		if (weight.length < r + 1) weight = new float[2 * r + 2];
		// exp(-(i^2 + j^2) / 2s^2) = e(i) * e(j): r + 1 exponentials instead of (2r + 1)^2.
		for (int i = 0; i <= r; i++)
			weight[i] = (float) Math.exp(-0.5 * i * i / (sigma * sigma));
		java.util.Arrays.fill(raw, 0);
		final float binsPerRad = (float) (BINS / (2 * Math.PI));
		final int w = g.width, h = g.height;
		final int y0 = Math.max(1, k.py - r), y1 = Math.min(h - 2, k.py + r);
		final int x0 = Math.max(1, k.px - r), x1 = Math.min(w - 2, k.px + r);
		for (int y = y0; y <= y1; y++) {
			final float wy = weight[Math.abs(y - k.py)];
			final int row = y * w;
			for (int x = x0; x <= x1; x++) {
				int bin = Math.round(g.angle[row + x] * binsPerRad);
				if (bin >= BINS) bin -= BINS;
				if (bin < 0) bin += BINS;
				raw[bin + 2] += wy * weight[Math.abs(x - k.px)] * g.magnitude[row + x];
			}
		}
		raw[0] = raw[BINS];
		raw[1] = raw[BINS + 1];
		raw[BINS + 2] = raw[2];
		raw[BINS + 3] = raw[3];
		float max = 0;
		for (int i = 0; i < BINS; i++) {
			final int c = i + 2;
			smooth[i] = (raw[c - 2] + raw[c + 2]) * (1f / 16) + (raw[c - 1] + raw[c + 1]) * (4f / 16) + raw[c] * (6f / 16);
			if (smooth[i] > max) max = smooth[i];
		}
		if (max <= 0) return 0;
		final float thr = (float) (PEAK_RATIO * max);
		int n = 0;
		for (int j = 0; j < BINS; j++) {
			final int l = j > 0 ? j - 1 : BINS - 1, rr = j < BINS - 1 ? j + 1 : 0;
			final float c = smooth[j];
			if (c > smooth[l] && c > smooth[rr] && c >= thr) {
				double bin = j + 0.5 * (smooth[l] - smooth[rr]) / (smooth[l] - 2 * c + smooth[rr]);
				double a = bin * (2 * Math.PI / BINS);
				if (a >= Math.PI) a -= 2 * Math.PI;
				if (a < -Math.PI) a += 2 * Math.PI;
				out[n++] = a;
			}
		}
		return n;
	}
}
