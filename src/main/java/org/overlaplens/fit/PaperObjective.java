package org.overlaplens.fit;

/**
 * The report's objective exactly, eq. (1)-(6): per observation X_i (tile pixel) -> X_ii (pixel in the
 * full tile frame: our matches are already in it, so the crop origin is 0) -> X_iii (undistorted by
 * eq. 1-2) -> X_iv (+ the tile's offset, held fixed); per track D = sqrt(sum_j |X_iv_j - mean X_iv|^2)
 * (eq. 3) over the tiles that see it; the objective is the mean D plus lambda R^sigma (eq. 4-6) with
 * the expected centre at the tile middle (the report's 6144 = 12288 / 2, generalised to w/2, h/2).
 * Evaluated over the normalised parameters (k = K R^2, cx = xc / (w/2) - 1, cy = yc / (h/2) - 1), so
 * R2 is cx^2 + cy^2. Flat arrays and no allocation: the offset sweep calls this about 10^5 times.
 */
public final class PaperObjective {

	final Tracks tracks;
	final double[] ox, oy;
	final double mx, my, r2norm;
	final int sigma;
	final double lambda;
	int evaluations;

	/** sigma = 0 (none), 1, 2 or 4. */
	public PaperObjective(final Tracks tracks, final double[] ox, final double[] oy, final int width,
		final int height, final int sigma, final double lambda)
	{
		this.tracks = tracks;
		this.ox = ox.clone();
		this.oy = oy.clone();
		this.mx = 0.5 * width;
		this.my = 0.5 * height;
		this.r2norm = mx * mx;
		this.sigma = sigma;
		this.lambda = lambda;
	}

	public static int sigma(final String regularizer) {
		switch (regularizer) {
			case "none": return 0;
			case "r1": return 1;
			case "r2": return 2;
			case "r4": return 4;
			default: return -1;
		}
	}

	public PaperObjective withOffsets(final double[] nox, final double[] noy) {
		return new PaperObjective(tracks, nox, noy, (int) Math.round(2 * mx), (int) Math.round(2 * my), sigma,
			lambda);
	}

	/** R^sigma of eq. (4)-(6). */
	public double regularizer(final double cx, final double cy) {
		final double q = cx * cx + cy * cy;
		switch (sigma) {
			case 1: return Math.sqrt(q);
			case 2: return q;
			case 4: return q * q;
			default: return 0;
		}
	}

	/** Objective: mean D + lambda R^sigma. */
	public double value(final double k, final double cx, final double cy) {
		evaluations++;
		final double d = meanD(k, cx, cy);
		return sigma == 0 ? d : d + lambda * regularizer(cx, cy);
	}

	/** Mean of eq. (3) over the tracks; +infinity where the model has a pole at an observation. */
	public double meanD(final double k, final double cx, final double cy) {
		final double kk = k / r2norm, xc = mx + cx * mx, yc = my + cy * my;
		final int[] start = tracks.start, tile = tracks.tile;
		final double[] x = tracks.x, y = tracks.y;
		final int nt = start.length - 1;
		double sum = 0;
		for (int t = 0; t < nt; t++) {
			final int a = start[t], b = start[t + 1];
			double sx = 0, sy = 0, sxx = 0;
			for (int o = a; o < b; o++) {
				final double dx = x[o] - xc, dy = y[o] - yc;
				final double den = 1 + kk * (dx * dx + dy * dy);
				if (!(den > 0)) return Double.POSITIVE_INFINITY;
				final double ux = xc + dx / den + ox[tile[o]], uy = yc + dy / den + oy[tile[o]];
				sx += ux;
				sy += uy;
				sxx += ux * ux + uy * uy;
			}
			// sum |u - mean|^2 = sum |u|^2 - |sum u|^2 / n; shifted by the first point for accuracy
			final int n = b - a;
			final double v = sxx - (sx * sx + sy * sy) / n;
			sum += v > 0 ? Math.sqrt(v) : 0;
		}
		return sum / nt;
	}
}
