package org.overlaplens.synth;

/**
 * A detail layer from real EM images: a grey image (plain float array) mirrored across its edges to
 * cover the whole plane without seams, sampled with bilinear interpolation and normalised to zero mean
 * and unit standard deviation, so that {@link Specimen} can modulate its intensity by it.
 */
public final class TextureLayer {

	private final float[] pixels;
	private final int width, height;
	private final double invScale;

	/**
	 * @param pixels row-major grey values (any range; copied and normalised)
	 * @param scale world pixels per texture pixel (e.g. 2 enlarges the texture twice)
	 */
	public TextureLayer(final float[] pixels, final int width, final int height, final double scale) {
		if (width < 2 || height < 2 || pixels.length != width * height)
			throw new IllegalArgumentException("texture must be at least 2x2 and hold width*height values");
		if (!(scale > 0)) throw new IllegalArgumentException("texture scale must be positive");
		double sum = 0, sum2 = 0;
		for (final float p : pixels) {
			sum += p;
			sum2 += (double) p * p;
		}
		final double mean = sum / pixels.length;
		final double sd = Math.sqrt(Math.max(1e-12, sum2 / pixels.length - mean * mean));
		this.pixels = new float[pixels.length];
		for (int i = 0; i < pixels.length; i++) this.pixels[i] = (float) ((pixels[i] - mean) / sd);
		this.width = width;
		this.height = height;
		this.invScale = 1 / scale;
	}

	/** Normalised texture value at world point (x, y). */
	public double value(final double x, final double y) {
		final double tx = x * invScale, ty = y * invScale;
		final double fx = Math.floor(tx), fy = Math.floor(ty);
		final long ix = (long) fx, iy = (long) fy;
		final double ax = tx - fx, ay = ty - fy;
		final int x0 = mirror(ix, width), x1 = mirror(ix + 1, width);
		final int y0 = mirror(iy, height) * width, y1 = mirror(iy + 1, height) * width;
		final double top = pixels[y0 + x0] + (pixels[y0 + x1] - pixels[y0 + x0]) * ax;
		final double bottom = pixels[y1 + x0] + (pixels[y1 + x1] - pixels[y1 + x0]) * ax;
		return top + (bottom - top) * ay;
	}

	/** Index of i in a sequence mirrored at its ends (period 2n, edge samples repeated). */
	static int mirror(final long i, final int n) {
		final long m = Math.floorMod(i, 2L * n);
		return (int) (m < n ? m : 2L * n - 1 - m);
	}

	/**
	 * Joins same-height images side by side (each mirrored so that the seams between them are
	 * continuous at least in value) into one texture of width sum(w).
	 */
	public static float[] joinSideBySide(final float[][] images, final int[] widths, final int height) {
		int total = 0;
		for (final int w : widths) total += w;
		final float[] out = new float[total * height];
		int x0 = 0;
		for (int k = 0; k < images.length; k++) {
			final boolean flip = (k & 1) == 1;
			for (int y = 0; y < height; y++) for (int x = 0; x < widths[k]; x++) {
				final int sx = flip ? widths[k] - 1 - x : x;
				out[y * total + x0 + x] = images[k][y * widths[k] + sx];
			}
			x0 += widths[k];
		}
		return out;
	}
}
