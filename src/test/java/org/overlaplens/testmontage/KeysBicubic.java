package org.overlaplens.testmontage;

/**
 * Keys' cubic convolution (a = -1/2) on a float raster, with the raster mirror-reflected at its borders
 * (reflect-101: the edge sample is not repeated, so the reflected raster is continuous and has no flat
 * seam). Deliberately not the bilinear sampling of the synth package: a second renderer should differ
 * from the first in every step a bug could hide in. Pixel centres at integer coordinates.
 */
final class KeysBicubic {

	private static final double A = -0.5;

	private final float[] pixels;
	private final int width, height;

	KeysBicubic(final float[] pixels, final int width, final int height) {
		if (width < 2 || height < 2 || pixels.length != width * height)
			throw new IllegalArgumentException("raster must be at least 2 x 2 and hold width * height values");
		this.pixels = pixels;
		this.width = width;
		this.height = height;
	}

	/** Keys' kernel: exact at integers (1 at 0, 0 elsewhere), C1, reproduces quadratics. */
	static double kernel(final double t) {
		final double x = Math.abs(t);
		if (x < 1) return ((A + 2) * x - (A + 3)) * x * x + 1;
		if (x < 2) return ((A * x - 5 * A) * x + 8 * A) * x - 4 * A;
		return 0;
	}

	/** Index i of a sequence of n samples reflected at both ends without repeating the edge (period 2n - 2). */
	static int reflect(final int i, final int n) {
		final int period = 2 * n - 2;
		int m = i % period;
		if (m < 0) m += period;
		return m < n ? m : period - m;
	}

	double sample(final double x, final double y) {
		final int x0 = (int) Math.floor(x), y0 = (int) Math.floor(y);
		final double fx = x - x0, fy = y - y0;
		final double[] wx = new double[4], wy = new double[4];
		for (int i = 0; i < 4; i++) {
			wx[i] = kernel(fx - (i - 1));
			wy[i] = kernel(fy - (i - 1));
		}
		final boolean inside = x0 >= 1 && y0 >= 1 && x0 + 2 < width && y0 + 2 < height;
		double sum = 0;
		for (int j = 0; j < 4; j++) {
			final int row = (inside ? y0 + j - 1 : reflect(y0 + j - 1, height)) * width;
			double s = 0;
			for (int i = 0; i < 4; i++) s += wx[i] * pixels[row + (inside ? x0 + i - 1 : reflect(x0 + i - 1, width))];
			sum += wy[j] * s;
		}
		return sum;
	}

	int width() {
		return width;
	}

	int height() {
		return height;
	}
}
