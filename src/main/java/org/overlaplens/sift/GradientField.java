package org.overlaplens.sift;

import org.overlaplens.util.Parallel;

/**
 * Gradient magnitude and direction of one Gaussian level, computed once for all its keypoints (their
 * windows overlap many times over, so per-keypoint gradients would cost more). Direction is
 * atan2(dy, dx) in image coordinates (y down), radians in [-pi, pi]; border pixels hold magnitude 0.
 */
final class GradientField {

	final int width, height;
	final float[] magnitude, angle;

	GradientField(final int width, final int height, final float[] magnitude, final float[] angle) {
		this.width = width;
		this.height = height;
		this.magnitude = magnitude;
		this.angle = angle;
	}

	/** Fills mag and ang (reused buffers of w * h) from level g. */
	static GradientField of(final float[] g, final int w, final int h, final float[] mag, final float[] ang,
		final Parallel par)
	{
		par.forEach(h, 16, (y0, y1) -> {
			for (int y = y0; y < y1; y++) {
				final int row = y * w;
				if (y == 0 || y == h - 1) {
					for (int x = 0; x < w; x++) {
						mag[row + x] = 0;
						ang[row + x] = 0;
					}
					continue;
				}
				mag[row] = 0;
				ang[row] = 0;
				mag[row + w - 1] = 0;
				ang[row + w - 1] = 0;
				for (int i = row + 1, e = row + w - 1; i < e; i++) {
					final float dx = g[i + 1] - g[i - 1], dy = g[i + w] - g[i - w];
					mag[i] = (float) Math.sqrt(dx * dx + dy * dy);
					ang[i] = atan2(dy, dx);
				}
			}
		});
		return new GradientField(w, h, mag, ang);
	}

	private static final float PI = (float) Math.PI, HALF_PI = (float) (Math.PI / 2);

	/** atan2 to about 1e-5 rad (a degree-11 odd polynomial for atan on [-1, 1]). */
	static float atan2(final float y, final float x) {
		final float ax = Math.abs(x), ay = Math.abs(y);
		if (ax == 0 && ay == 0) return 0;
		final boolean swap = ay > ax;
		final float z = swap ? ax / ay : ay / ax;
		final float z2 = z * z;
		float a = z * (0.99997726f + z2 * (-0.33262347f + z2 * (0.19354346f + z2 * (-0.11643287f + z2 *
			(0.05265332f + z2 * -0.01172120f)))));
		if (swap) a = HALF_PI - a;
		if (x < 0) a = PI - a;
		return y < 0 ? -a : a;
	}
}
