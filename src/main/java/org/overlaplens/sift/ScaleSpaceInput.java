package org.overlaplens.sift;

/** Optional 2x upsampling of the input (Lowe's "-1 octave"): new pixel 2i sits on old pixel i. */
final class ScaleSpaceInput {

	private ScaleSpaceInput() {}

	static float[] upsample(final float[] a, final int w, final int h) {
		final int w2 = 2 * w, h2 = 2 * h;
		final float[] out = new float[w2 * h2];
		for (int y = 0; y < h2; y++) {
			final int ya = y / 2, yb = Math.min(h - 1, ya + (y & 1));
			for (int x = 0; x < w2; x++) {
				final int xa = x / 2, xb = Math.min(w - 1, xa + (x & 1));
				out[y * w2 + x] = 0.25f * (a[ya * w + xa] + a[ya * w + xb] + a[yb * w + xa] + a[yb * w + xb]);
			}
		}
		return out;
	}
}
