package org.overlaplens.fit;

/**
 * The method report's mean-distance objective exactly, eq. (1)-(6): per observation X_i (tile pixel) -> X_ii (pixel in the
 * full tile frame: our matches are already in it, so the crop origin is 0) -> X_iii (undistorted by
 * eq. 1-2) -> X_iv (+ the tile's offset, held fixed); per track D = sqrt(sum_j |X_iv_j - mean X_iv|^2)
 * (eq. 3) over the tiles that see it; the objective is the mean D plus lambda R^sigma (eq. 4-6) with
 * the expected centre at the tile middle (the report's 6144 = 12288 / 2, generalised to w/2, h/2).
 * Evaluated over the normalised parameters (k = K R^2, cx = xc / (w/2) - 1, cy = yc / (h/2) - 1), so
 * R2 is cx^2 + cy^2. Flat arrays, scratch allocated once per objective: the offset sweep calls this
 * about 10^5 times.
 */
public final class MeanDistanceObjective {

	final Tracks tracks;
	final double[] ox, oy;
	final double mx, my, r2norm;
	final int sigma;
	final double lambda;
	int evaluations;
	/** Scratch of {@link #pairSum} (one objective is used by one thread at a time). */
	private double[] qa, qb, qy;

	/** sigma = 0 (none), 1, 2 or 4. */
	public MeanDistanceObjective(final Tracks tracks, final double[] ox, final double[] oy, final int width,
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

	public MeanDistanceObjective withOffsets(final double[] nox, final double[] noy) {
		return new MeanDistanceObjective(tracks, nox, noy, (int) Math.round(2 * mx), (int) Math.round(2 * my), sigma,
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

	/**
	 * Mean of eq. (3) over the tracks; +infinity where the model has a pole at an observation. Two-point
	 * tracks (nearly all) go through {@link #pairSum}; the others (the 4-way points) through the general loop.
	 */
	public double meanD(final double k, final double cx, final double cy) {
		final double kk = k / r2norm, xc = mx + cx * mx, yc = my + cy * my;
		final Tracks tr = tracks;
		final int nt = tr.count();
		// 1 + kk r^2 >= 1 for kk >= 0: a pole needs a negative (or non-finite) K; then check every point exactly
		if (!(kk >= 0 && kk < Double.POSITIVE_INFINITY && Double.isFinite(xc) && Double.isFinite(yc)) && pairPole(
			kk, xc, yc)) return Double.POSITIVE_INFINITY;
		double sum = pairSum(kk, xc, yc);
		final int[] start = tr.start, tile = tr.tile;
		final double[] x = tr.x, y = tr.y;
		for (final int t : tr.multi) {
			final int a = start[t], b = start[t + 1];
			// sum |u - mean|^2 = sum |u - u0|^2 - |sum (u - u0)|^2 / n, about the first point u0 for accuracy
			double u0x = 0, u0y = 0, sx = 0, sy = 0, sxx = 0;
			for (int o = a; o < b; o++) {
				final double dx = x[o] - xc, dy = y[o] - yc;
				final double den = 1 + kk * (dx * dx + dy * dy);
				if (!(den > 0)) return Double.POSITIVE_INFINITY;
				final double ux = xc + dx / den + ox[tile[o]], uy = yc + dy / den + oy[tile[o]];
				if (o == a) {
					u0x = ux;
					u0y = uy;
				}
				final double vx = ux - u0x, vy = uy - u0y;
				sx += vx;
				sy += vy;
				sxx += vx * vx + vy * vy;
			}
			final int n = b - a;
			final double v = sxx - (sx * sx + sy * sy) / n;
			sum += v > 0 ? Math.sqrt(v) : 0;
		}
		return sum / nt;
	}

	/** True when 1 + kk r^2 is not positive at an observation of a two-point track. */
	private boolean pairPole(final double kk, final double xc, final double yc) {
		final Tracks tr = tracks;
		for (int i = 0; i < tr.pxa.length; i++) {
			final double ax = tr.pxa[i] - xc, ay = tr.pya[i] - yc, bx = tr.pxb[i] - xc, by = tr.pyb[i] - yc;
			if (!(1 + kk * (ax * ax + ay * ay) > 0) || !(1 + kk * (bx * bx + by * by) > 0)) return true;
		}
		return false;
	}

	/**
	 * Sum of eq. (3) over the two-point tracks, tile pair by tile pair: there D = |u_a - u_b| / sqrt(2) and the
	 * offsets enter only as the pair's offset difference. Written as simple passes over flat arrays (1 / den
	 * of a, of b, the residual's y, its x, its length, the sum) because the JIT turns loops that simple into
	 * SIMD code and the one-loop form (two divisions and a square root per track) into scalar code 3x slower;
	 * the offset sweep calls this ~3 x 10^4 times on ~3 x 10^4 tracks. No pole here (see {@link #meanD}).
	 */
	private double pairSum(final double kk, final double xc, final double yc) {
		final Tracks tr = tracks;
		final double[] pxa = tr.pxa, pya = tr.pya, pxb = tr.pxb, pyb = tr.pyb;
		if (qa == null) {
			qa = new double[pxa.length];
			qb = new double[pxa.length];
			qy = new double[pxa.length];
		}
		final double[] qa = this.qa, qb = this.qb, qy = this.qy;
		double sum = 0;
		for (int g = 0; g + 1 < tr.pairStart.length; g++) {
			final int a = tr.pairTiles[2 * g], b = tr.pairTiles[2 * g + 1];
			final double odx = ox[a] - ox[b], ody = oy[a] - oy[b];
			final int from = tr.pairStart[g], to = tr.pairStart[g + 1];
			for (int i = from; i < to; i++) {
				final double ax = pxa[i] - xc, ay = pya[i] - yc;
				qa[i] = 1 / (1 + kk * (ax * ax + ay * ay));
			}
			for (int i = from; i < to; i++) {
				final double bx = pxb[i] - xc, by = pyb[i] - yc;
				qb[i] = 1 / (1 + kk * (bx * bx + by * by));
			}
			for (int i = from; i < to; i++)
				qy[i] = (pya[i] - yc) * qa[i] - (pyb[i] - yc) * qb[i] + ody;
			for (int i = from; i < to; i++)
				qa[i] = (pxa[i] - xc) * qa[i] - (pxb[i] - xc) * qb[i] + odx;
			for (int i = from; i < to; i++)
				qy[i] = Math.sqrt(qa[i] * qa[i] + qy[i] * qy[i]);
			// four partial sums: the additions overlap instead of waiting on each other
			double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
			int i = from;
			for (; i + 3 < to; i += 4) {
				s0 += qy[i];
				s1 += qy[i + 1];
				s2 += qy[i + 2];
				s3 += qy[i + 3];
			}
			for (; i < to; i++) s0 += qy[i];
			sum += (s0 + s1 + (s2 + s3)) * HALF;
		}
		return sum;
	}

	private static final double HALF = Math.sqrt(0.5);
}
