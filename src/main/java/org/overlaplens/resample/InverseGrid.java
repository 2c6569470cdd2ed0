package org.overlaplens.resample;

/**
 * The inverse of a lens correction (corrected -> raw pixel) sampled every {@code step} px over a w x h output
 * and interpolated bilinearly in between: one Newton inversion per node instead of per pixel. The map is smooth
 * (a 13 px correction at the corners of a 12288 px tile bends by ~1e-6 px per px^2), so over 16 px cells the
 * interpolation is off by ~1e-4 px at most. Nodes where the inverse does not exist hold NaN, and so do the
 * pixels of their cells.
 */
public final class InverseGrid {

	/** corrected (x, y) -> raw (out[0], out[1]); NaN where there is none. */
	public interface Inverse {
		void inverse(double x, double y, double[] out);
	}

	public final int width, height, step;
	private final int nx, ny;
	private final double[] gx, gy;

	public InverseGrid(final Inverse inverse, final int width, final int height, final int step) {
		if (width < 1 || height < 1 || step < 1) throw new IllegalArgumentException("bad grid");
		this.width = width;
		this.height = height;
		this.step = step;
		this.nx = (width - 1 + step - 1) / step + 1;
		this.ny = (height - 1 + step - 1) / step + 1;
		gx = new double[nx * ny];
		gy = new double[nx * ny];
		final double[] o = new double[2];
		for (int j = 0; j < ny; j++) for (int i = 0; i < nx; i++) {
			inverse.inverse((double) i * step, (double) j * step, o);
			gx[j * nx + i] = o[0];
			gy[j * nx + i] = o[1];
		}
	}

	/** The raw position of output pixel (x, y) (pixel centres at integers) into out. */
	public void at(final int x, final int y, final double[] out) {
		final int i = Math.min(x / step, nx - 2 < 0 ? 0 : nx - 2), j = Math.min(y / step, ny - 2 < 0 ? 0 : ny - 2);
		final double fx = nx < 2 ? 0 : (x - (double) i * step) / step, fy = ny < 2 ? 0 : (y - (double) j * step) / step;
		final int i1 = Math.min(i + 1, nx - 1), j1 = Math.min(j + 1, ny - 1);
		final int a = j * nx + i, b = j * nx + i1, c = j1 * nx + i, d = j1 * nx + i1;
		out[0] = (1 - fy) * ((1 - fx) * gx[a] + fx * gx[b]) + fy * ((1 - fx) * gx[c] + fx * gx[d]);
		out[1] = (1 - fy) * ((1 - fx) * gy[a] + fx * gy[b]) + fy * ((1 - fx) * gy[c] + fx * gy[d]);
	}

	/**
	 * {min, max} of the raw y over output rows [y0, y0 + rows) (NaN nodes ignored; {+inf, -inf} when all are):
	 * interpolated values lie between their nodes', so the nodes of the rows' cells bound them.
	 */
	public double[] rawRowRange(final int y0, final int rows) {
		final int last = Math.max(0, ny - 2);
		final int j0 = Math.min(y0 / step, last), j1 = Math.min(ny - 1, Math.min((y0 + rows - 1) / step, last) + 1);
		double lo = Double.POSITIVE_INFINITY, hi = Double.NEGATIVE_INFINITY;
		for (int j = j0; j <= j1; j++) for (int i = 0; i < nx; i++) {
			final double v = gy[j * nx + i];
			if (v < lo) lo = v;
			if (v > hi) hi = v;
		}
		return new double[] { lo, hi };
	}
}
