package org.overlaplens.match;

import java.util.ArrayList;
import java.util.List;

import org.overlaplens.sift.Feature;

/**
 * Robust correction of a pair's approximate offset (montage alignment of distorted tiles or stage
 * coordinates are only good to tens of pixels). For a deterministic subsample of A's features, the
 * closest descriptor below {@code norm} among B's features within +-tolerance px of the predicted
 * position votes its world displacement into a 2D histogram with 1 px bins; the mode of the 3x3-smoothed
 * histogram is refined by a few mean-shift steps over the votes within {@code radius} px. Wrong partners
 * spread over the (2 tol + 1)^2 bins while true ones pile up in a few, so a large fraction of outliers is
 * tolerated. Candidates come from a spatial grid, never all pairs. A periodic specimen gives several
 * comparable peaks, one per period: the estimate is then ambiguous ({@link TranslationEstimate#alternatives})
 * and takes the peak nearest the project's offset; {@link OffsetSolver#consistent} may revise that choice.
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
			// NaN (a feature without a position) must not land in the zero bin: (int) Math.round(NaN) is 0
			if (!(Math.abs(dx) <= half && Math.abs(dy) <= half)) continue;
			final int bx = (int) Math.round(dx) + half, by = (int) Math.round(dy) + half;
			if (bx < 0 || by < 0 || bx >= side || by >= side) continue;
			hist[by * side + bx]++;
			vx[votes] = dx;
			vy[votes] = dy;
			votes++;
		}
		if (votes == 0) return new TranslationEstimate(0, 0, 0, 0, Double.NaN);
		final int[] smooth = smoothed(hist, side);
		// the peaks: separated local maxima of the smoothed histogram, strongest first
		final List<int[]> peaks = peaks(smooth, side, half);
		final int top = peaks.get(0)[2];
		// A periodic specimen (a calibration grating) gives one peak per period, all about as strong: the
		// histogram cannot tell them apart. Among the comparable ones the project's offset decides (the
		// correction nearest zero); the estimate says it was ambiguous, with where the others are.
		final List<double[]> comparable = new ArrayList<>();
		int pick = 0;
		double pickNorm = Double.POSITIVE_INFINITY;
		for (int k = 0; k < peaks.size(); k++) {
			final int[] pk = peaks.get(k);
			if (pk[2] < COMPARABLE * top) continue;
			final double[] refined = refine(vx, vy, votes, pk[0] - half, pk[1] - half);
			comparable.add(refined);
			final double nrm = Math.hypot(pk[0] - half, pk[1] - half);
			if (nrm < pickNorm) {
				pickNorm = nrm;
				pick = comparable.size() - 1;
			}
		}
		final double[] best = comparable.get(pick);
		final List<double[]> others = new ArrayList<>();
		for (int k = 0; k < comparable.size(); k++)
			if (k != pick) others.add(new double[] { comparable.get(k)[0], comparable.get(k)[1], comparable.get(k)[2] });
		return new TranslationEstimate(best[0], best[1], votes, (int) best[2], best[3], others);
	}

	/**
	 * A secondary peak with at least this fraction of the strongest one's smoothed votes makes the estimate
	 * ambiguous. On random texture wrong partners spread over thousands of bins and the second peak stays
	 * below a tenth of the first; on a grating every partner is about as good as the true one, so each
	 * vote picks one of the peaks by chance and with tens of votes per peak their counts differ by half.
	 */
	static final double COMPARABLE = 0.3;

	/** 3x3 box sum of the histogram. */
	private static int[] smoothed(final int[] hist, final int side) {
		final int[] out = new int[hist.length];
		for (int y = 0; y < side; y++)
			for (int x = 0; x < side; x++) {
				int s = 0;
				for (int yy = Math.max(0, y - 1); yy <= Math.min(side - 1, y + 1); yy++)
					for (int xx = Math.max(0, x - 1); xx <= Math.min(side - 1, x + 1); xx++) s += hist[yy * side + xx];
				out[y * side + x] = s;
			}
		return out;
	}

	/**
	 * {x bin, y bin, smoothed votes} of the strongest bin, then of each further bin that is the strongest
	 * within SEPARATION bins of itself and farther than that from every stronger peak; ties go to the
	 * smaller |shift|, then raster order (the order the single mode used to be chosen by).
	 */
	private static List<int[]> peaks(final int[] smooth, final int side, final int half) {
		final Integer[] order = new Integer[smooth.length];
		for (int i = 0; i < order.length; i++) order[i] = i;
		java.util.Arrays.sort(order, (p, q) -> {
			if (smooth[p] != smooth[q]) return Integer.compare(smooth[q], smooth[p]);
			final int c = Double.compare(Math.hypot(p % side - half, p / side - half), Math.hypot(q % side - half, q /
				side - half));
			return c != 0 ? c : Integer.compare(p, q);
		});
		final List<int[]> out = new ArrayList<>();
		for (final int i : order) {
			if (smooth[i] == 0 || (!out.isEmpty() && smooth[i] < COMPARABLE * out.get(0)[2])) break;
			final int x = i % side, y = i / side;
			boolean separate = true;
			for (final int[] pk : out)
				if (Math.max(Math.abs(pk[0] - x), Math.abs(pk[1] - y)) <= SEPARATION) separate = false;
			if (separate) out.add(new int[] { x, y, smooth[i] });
		}
		return out;
	}

	/** Peaks closer than this (bins, each axis) are one peak: the spread of one true peak under distortion. */
	static final int SEPARATION = 6;

	/** Mean shift over the votes within radius of (mx, my): {dx, dy, support, spread}. */
	private double[] refine(final double[] vx, final double[] vy, final int votes, double mx, double my) {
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
		return new double[] { mx, my, support, spread };
	}
}
