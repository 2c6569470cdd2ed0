package org.overlaplens.sift;

import org.overlaplens.util.Parallel;

/**
 * Separable Gaussian blur of a row-major float image with mirrored borders (OpenCV's REFLECT_101).
 * Both passes are written as long "row += k * (row shifted left + row shifted right)" loops that the
 * JIT vectorises; the vertical pass works on column blocks that stay in L1/L2 cache.
 */
final class GaussianBlur {

	/** Kernel half-width in sigmas; the tail beyond holds < 0.05% of the weight. */
	static final double RADIUS_SIGMAS = 3.5;

	/** SIFT's blurs stay below 2 * 20 (SiftParameters' initialSigma bound); this guards the kernel's size. */
	static final double MAX_SIGMA = 1000;

	private GaussianBlur() {}

	/** Half kernel k[0..r], normalised so that k[0] + 2 * sum k[1..r] = 1. */
	static float[] kernel(final double sigma) {
		if (!(sigma > 0 && sigma <= MAX_SIGMA)) throw new IllegalArgumentException("blur sigma " + sigma +
			" is outside (0, " + MAX_SIGMA + "]");
		final int r = Math.max(1, (int) Math.ceil(RADIUS_SIGMAS * sigma));
		final double[] k = new double[r + 1];
		double sum = 0;
		for (int i = 0; i <= r; i++) {
			k[i] = Math.exp(-0.5 * i * i / (sigma * sigma));
			sum += i == 0 ? k[i] : 2 * k[i];
		}
		final float[] f = new float[r + 1];
		for (int i = 0; i <= r; i++)
			f[i] = (float) (k[i] / sum);
		return f;
	}

	/** Scratch for {@link #blur}: h rows of w pixels. */
	static float[][] scratch(final int w, final int h) {
		return new float[h][w];
	}

	/** dst = src blurred by sigma; tmp is scratch from {@link #scratch}; src may be dst. */
	static void blur(final float[] src, final float[] dst, final float[][] tmp, final int w, final int h,
		final double sigma, final Parallel par)
	{
		final float[] k = kernel(sigma);
		par.forEach(h, 16, (y0, y1) -> horizontal(src, tmp, w, k, y0, y1));
		par.forEach(h, 16, (y0, y1) -> vertical(tmp, dst, w, h, k, y0, y1));
	}

	private static void horizontal(final float[] src, final float[][] dst, final int w, final float[] k,
		final int y0, final int y1)
	{
		final int r = k.length - 1;
		final float[] pad = new float[w + 2 * r], a = new float[w], b = new float[w], acc = new float[w];
		for (int y = y0; y < y1; y++) {
			final int row = y * w;
			System.arraycopy(src, row, pad, r, w);
			for (int i = 1; i <= r; i++) {
				pad[r - i] = src[row + mirror(-i, w)];
				pad[r + w - 1 + i] = src[row + mirror(w - 1 + i, w)];
			}
			System.arraycopy(pad, r, a, 0, w);
			scale(acc, a, k[0], w);
			for (int i = 1; i <= r; i++) {
				System.arraycopy(pad, r - i, a, 0, w);
				System.arraycopy(pad, r + i, b, 0, w);
				addPair(acc, a, b, k[i], w);
			}
			System.arraycopy(acc, 0, dst[y], 0, w);
		}
	}

	/** Rows are separate arrays here, so the taps need no copying. */
	private static void vertical(final float[][] src, final float[] dst, final int w, final int h, final float[] k,
		final int y0, final int y1)
	{
		final int r = k.length - 1;
		final float[] acc = new float[w];
		for (int y = y0; y < y1; y++) {
			scale(acc, src[y], k[0], w);
			for (int i = 1; i <= r; i++)
				addPair(acc, src[mirror(y - i, h)], src[mirror(y + i, h)], k[i], w);
			System.arraycopy(acc, 0, dst, y * w, w);
		}
	}

	/*
	 * The arithmetic loops index every array at the same x: HotSpot's auto-vectoriser (JDK 11-17) gives
	 * up on loads at different unknown offsets, so shifted rows are first copied into aligned buffers
	 * (System.arraycopy is a fast memcpy). This made a blur about 4x faster than offset indexing.
	 */
	private static void scale(final float[] acc, final float[] a, final float k, final int n) {
		for (int x = 0; x < n; x++)
			acc[x] = k * a[x];
	}

	private static void addPair(final float[] acc, final float[] a, final float[] b, final float k, final int n) {
		for (int x = 0; x < n; x++)
			acc[x] += k * (a[x] + b[x]);
	}

	/** Index i reflected into [0, n) without repeating the edge pixel (REFLECT_101). */
	static int mirror(int i, final int n) {
		if (n == 1) return 0;
		final int period = 2 * (n - 1);
		i = Math.floorMod(i, period);
		return i < n ? i : period - i;
	}
}
