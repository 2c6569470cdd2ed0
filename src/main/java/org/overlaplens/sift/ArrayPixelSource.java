package org.overlaplens.sift;

/** A {@link PixelSource} over a row-major float array (row y starts at y * width). */
public final class ArrayPixelSource implements PixelSource {

	private final float[] pixels;
	private final int width, height;
	private final double black, white;

	/** Maps the array's minimum to 0 and its maximum to 1 (a constant image maps to 0). */
	public ArrayPixelSource(final float[] pixels, final int width, final int height) {
		this(pixels, width, height, min(pixels), max(pixels));
	}

	public ArrayPixelSource(final float[] pixels, final int width, final int height, final double black,
		final double white)
	{
		if (width <= 0 || height <= 0 || (long) width * height != pixels.length)
			throw new IllegalArgumentException("array of " + pixels.length + " pixels is not " + width + " x " + height);
		this.pixels = pixels;
		this.width = width;
		this.height = height;
		this.black = black;
		this.white = white == black ? black + 1 : white;
	}

	@Override
	public int width() {
		return width;
	}

	@Override
	public int height() {
		return height;
	}

	@Override
	public void readRow(final int y, final int x0, final int w, final float[] dst, final int off) {
		System.arraycopy(pixels, y * width + x0, dst, off, w);
	}

	@Override
	public double black() {
		return black;
	}

	@Override
	public double white() {
		return white;
	}

	private static double min(final float[] a) {
		float m = Float.POSITIVE_INFINITY;
		for (final float v : a)
			if (v < m) m = v;
		return m;
	}

	private static double max(final float[] a) {
		float m = Float.NEGATIVE_INFINITY;
		for (final float v : a)
			if (v > m) m = v;
		return m;
	}
}
