package org.overlaplens.match;

import java.util.List;

import org.overlaplens.sift.Feature;

/**
 * Robust correction of a pair's approximate offset (montage alignment of distorted tiles or stage
 * coordinates are only good to tens of pixels). For a deterministic subsample of A's features, the
 * closest descriptor below {@code norm} among B's features within +-tolerance px of the predicted
 * position votes its world displacement into a 2D histogram with 1 px bins; the mode of the 3x3-smoothed
 * histogram is refined by a few mean-shift steps over the votes within {@code radius} px. Wrong partners
 * spread over the (2 tol + 1)^2 bins while true ones pile up in a few, so a large fraction of outliers is
 * tolerated. Candidates come from a spatial grid, never all pairs.
 */
public final class TranslationEstimator {

	private double tolerance = 64, norm = WindowMatcher.DEFAULT_NORM, radius = 3;
	private int maxSamples = 20000;

	/** Largest offset error (px, each axis) the search covers. */
	public TranslationEstimator tolerance(final double t) {
		if (!(t >= 1)) throw new IllegalArgumentException("tolerance must be at least 1 px");
		tolerance = t;
		return this;
	}

	public TranslationEstimator norm(final double t) {
		norm = t;
		return this;
	}

	/** Radius (px) of the votes averaged around the mode; about the spread distortion causes in the overlap. */
	public TranslationEstimator radius(final double r) {
		radius = r;
		return this;
	}

	/** At most this many features of A vote (every k-th by index). */
	public TranslationEstimator maxSamples(final int n) {
		maxSamples = Math.max(1, n);
		return this;
	}

	public TranslationEstimate estimate(final List<Feature> a, final TileGeometry tileA, final List<Feature> b,
		final TileGeometry tileB)
	{
		return estimate(new FeatureIndex(a), tileA, new FeatureIndex(b), tileB);
	}

	public TranslationEstimate estimate(final FeatureIndex a, final TileGeometry tileA, final FeatureIndex b,
		final TileGeometry tileB)
	{
		final int half = (int) Math.ceil(tolerance), side = 2 * half + 1;
		final int[] hist = new int[side * side];
		final int step = Math.max(1, (a.n + maxSamples - 1) / maxSamples);
		final double[] vx = new double[(a.n + step - 1) / step], vy = new double[vx.length];
		int votes = 0;
		final FeatureIndex.Grid grid = b.n == 0 ? null : b.grid(Math.max(16, tolerance));
		final int t2 = (int) Math.ceil(norm * norm) - 1;
		final double[] p = new double[2], w = new double[2], q = new double[2];
		for (int i = 0; i < a.n && grid != null; i += step) {
			tileA.toWorld(a.x[i], a.y[i], w);
			tileB.toLocal(w[0], w[1], p);
			if (!grid.touches(p[0], p[1], tolerance)) continue;
			int bestJ = -1, bestD = t2 + 1;
			for (int r = grid.row(p[1] - tolerance); r <= grid.row(p[1] + tolerance); r++)
				for (int c = grid.col(p[0] - tolerance); c <= grid.col(p[0] + tolerance); c++) {
					final int cell = grid.cellIndex(c, r);
					for (int k = grid.start[cell]; k < grid.start[cell + 1]; k++) {
						final int j = grid.order[k];
						if (Math.abs(b.x[j] - p[0]) > tolerance || Math.abs(b.y[j] - p[1]) > tolerance) continue;
						final int d = a.distanceSquared(i, b, j, bestD);
						if (d < bestD || (d == bestD && j < bestJ)) {
							bestD = d;
							bestJ = j;
						}
					}
				}
			if (bestJ < 0 || bestD > t2) continue;
			// B must move by (world of A's point) - (world of B's point)
			tileB.toWorld(b.x[bestJ], b.y[bestJ], q);
			final double dx = w[0] - q[0], dy = w[1] - q[1];
			final int bx = (int) Math.round(dx) + half, by = (int) Math.round(dy) + half;
			if (bx < 0 || by < 0 || bx >= side || by >= side) continue;
			hist[by * side + bx]++;
			vx[votes] = dx;
			vy[votes] = dy;
			votes++;
		}
		if (votes == 0) return new TranslationEstimate(0, 0, 0, 0, Double.NaN);
		// mode of the 3x3 box-smoothed histogram; ties go to the smaller |shift|, then raster order
		int bestBin = -1, bestSum = -1;
		double bestNorm = Double.POSITIVE_INFINITY;
		for (int y = 0; y < side; y++)
			for (int x = 0; x < side; x++) {
				int s = 0;
				for (int yy = Math.max(0, y - 1); yy <= Math.min(side - 1, y + 1); yy++)
					for (int xx = Math.max(0, x - 1); xx <= Math.min(side - 1, x + 1); xx++) s += hist[yy * side + xx];
				final double nrm = Math.hypot(x - half, y - half);
				if (s > bestSum || (s == bestSum && nrm < bestNorm)) {
					bestSum = s;
					bestBin = y * side + x;
					bestNorm = nrm;
				}
			}
		double mx = bestBin % side - half, my = bestBin / side - half;
		int support = 0;
		double spread = Double.NaN;
		for (int iter = 0; iter < 10; iter++) {
			double sx = 0, sy = 0, sxx = 0;
			int n = 0;
			for (int k = 0; k < votes; k++) {
				final double ex = vx[k] - mx, ey = vy[k] - my;
				if (ex * ex + ey * ey > radius * radius) continue;
				sx += vx[k];
				sy += vy[k];
				sxx += ex * ex + ey * ey;
				n++;
			}
			if (n == 0) break;
			final double nx = sx / n, ny = sy / n;
			support = n;
			spread = Math.sqrt(sxx / (2.0 * n));
			final boolean done = Math.hypot(nx - mx, ny - my) < 1e-3;
			mx = nx;
			my = ny;
			if (done) break;
		}
		return new TranslationEstimate(mx, my, votes, support, spread);
	}
}
