package org.overlaplens.resample;

/**
 * Resamples a tile through a lens correction by inverse mapping, one strip of output rows at a time: each output
 * pixel takes the raw tile's value at the raw position of its corrected coordinate ({@link InverseGrid}),
 * bilinearly or bicubically interpolated (Keys' cubic, a = -1/2, as ImageJ). The caller reads only the band of
 * raw rows the strip needs ({@link #rawRows}), so a 12288 px tile never sits whole in memory. Positions outside
 * the raw tile (more than half a pixel beyond its edge pixels) get the fill value; inside, edge pixels repeat.
 */
public final class StripResampler {

	private StripResampler() {}

	public enum Interpolation { BILINEAR, BICUBIC }

	/** Raw rows [first, end) that output rows [y0, y0 + rows) read, within [0, rawHeight); first >= end: none. */
	public static int[] rawRows(final InverseGrid g, final int y0, final int rows, final int rawHeight) {
		final double[] r = g.rawRowRange(y0, rows);
		if (!(r[0] <= r[1])) return new int[] { 0, 0 };
		final int first = (int) Math.max(0, Math.floor(r[0]) - 2);
		final int end = (int) Math.min(rawHeight, Math.floor(r[1]) + 3);
		return new int[] { Math.min(first, end), end };
	}

	/**
	 * @param band raw rows [bandY0, bandY0 + bandRows) of the raw tile, rawWidth per row
	 * @param out output rows [y0, y0 + rows), g.width per row
	 */
	public static void resample(final InverseGrid g, final int y0, final int rows, final float[] band, final int bandY0,
		final int bandRows, final int rawWidth, final int rawHeight, final Interpolation ip, final float fill,
		final float[] out)
	{
		resample(g, y0, rows, band, bandY0, bandRows, rawWidth, rawHeight, ip, fill, out, 0);
	}

	/** As above, output row y0 + r written at out[outOffset + r * g.width] (threads share one strip buffer). */
	public static void resample(final InverseGrid g, final int y0, final int rows, final float[] band, final int bandY0,
		final int bandRows, final int rawWidth, final int rawHeight, final Interpolation ip, final float fill,
		final float[] out, final int outOffset)
	{
		final double[] p = new double[2];
		final int w = g.width;
		for (int r = 0; r < rows; r++) {
			final int y = y0 + r;
			for (int x = 0; x < w; x++) {
				g.at(x, y, p);
				final double sx = p[0], sy = p[1];
				final float v;
				if (!(sx >= -0.5 && sx <= rawWidth - 0.5 && sy >= -0.5 && sy <= rawHeight - 0.5)) v = fill;
				else v = ip == Interpolation.BILINEAR ? bilinear(band, bandY0, bandRows, rawWidth, rawHeight, sx, sy)
					: bicubic(band, bandY0, bandRows, rawWidth, rawHeight, sx, sy);
				out[outOffset + r * w + x] = v;
			}
		}
	}

	private static float value(final float[] band, final int bandY0, final int bandRows, final int w, final int h,
		final int x, final int y)
	{
		final int xx = x < 0 ? 0 : x >= w ? w - 1 : x;
		final int yy = (y < 0 ? 0 : y >= h ? h - 1 : y) - bandY0;
		if (yy < 0 || yy >= bandRows) throw new IllegalStateException("raw row " + (yy + bandY0) + " is not in the band");
		return band[yy * w + xx];
	}

	static float bilinear(final float[] band, final int bandY0, final int bandRows, final int w, final int h,
		final double sx, final double sy)
	{
		final int x0 = (int) Math.floor(sx), y0 = (int) Math.floor(sy);
		final double fx = sx - x0, fy = sy - y0;
		final double a = value(band, bandY0, bandRows, w, h, x0, y0), b = value(band, bandY0, bandRows, w, h, x0 + 1, y0);
		final double c = value(band, bandY0, bandRows, w, h, x0, y0 + 1), d = value(band, bandY0, bandRows, w, h, x0 + 1,
			y0 + 1);
		return (float) ((1 - fy) * ((1 - fx) * a + fx * b) + fy * ((1 - fx) * c + fx * d));
	}

	static float bicubic(final float[] band, final int bandY0, final int bandRows, final int w, final int h,
		final double sx, final double sy)
	{
		final int x0 = (int) Math.floor(sx), y0 = (int) Math.floor(sy);
		final double fx = sx - x0, fy = sy - y0;
		double s = 0;
		for (int j = -1; j <= 2; j++) {
			final double wy = keys(j - fy);
			double row = 0;
			for (int i = -1; i <= 2; i++) row += keys(i - fx) * value(band, bandY0, bandRows, w, h, x0 + i, y0 + j);
			s += wy * row;
		}
		return (float) s;
	}

	/** Keys' cubic convolution kernel with a = -1/2. */
	static double keys(final double t) {
		final double x = Math.abs(t);
		if (x <= 1) return (1.5 * x - 2.5) * x * x + 1;
		if (x < 2) return ((-0.5 * x + 2.5) * x - 4) * x + 2;
		return 0;
	}
}
