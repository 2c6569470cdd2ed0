package org.overlaplens.match;

import java.util.ArrayList;
import java.util.List;

import org.overlaplens.sift.Feature;
import org.overlaplens.util.Parallel;

/**
 * The report's match filter (section 2): fixing tile A, a feature of tile B matches a feature of A when
 * it lies within {@code window} w px (Euclidean) of the position the tiles' affines predict for it (A's
 * pixel -> world -> B's pixel) and its descriptor is the closest one there, with L2 distance below
 * {@code norm} t (OpenCV units). Candidates come from a spatial grid (cell = w), never an all-pairs search.
 * <p>
 * Options: Lowe's ratio test (off by default; best &lt; ratio * second best within the window) and
 * mutual best (on by default: B's feature must also pick A's feature as its closest within the window
 * around its own prediction; WindowMatcherTest measures that it removes confusions between repeated
 * structures at a negligible loss of true pairs). Output is ordered by A's feature index and does not
 * depend on the number of threads.
 */
public final class WindowMatcher {

	public static final double DEFAULT_WINDOW = 10, DEFAULT_NORM = 200;
	/** Fewer features than this per chunk are not worth a thread. */
	private static final int MIN_CHUNK = 1024;

	private double window = DEFAULT_WINDOW, norm = DEFAULT_NORM, ratio = 0;
	private boolean mutual = true;
	private int threads = 1;

	public WindowMatcher window(final double w) {
		if (!(w > 0)) throw new IllegalArgumentException("window must be positive");
		window = w;
		return this;
	}

	public WindowMatcher norm(final double t) {
		if (!(t > 0)) throw new IllegalArgumentException("norm must be positive");
		norm = t;
		return this;
	}

	/** Ratio test threshold in (0, 1]; 0 turns it off. */
	public WindowMatcher ratio(final double r) {
		if (!(r >= 0 && r <= 1)) throw new IllegalArgumentException("ratio must lie in [0, 1]");
		ratio = r;
		return this;
	}

	public WindowMatcher mutual(final boolean m) {
		mutual = m;
		return this;
	}

	public WindowMatcher threads(final int n) {
		threads = Math.max(1, n);
		return this;
	}

	public double window() {
		return window;
	}

	public double norm() {
		return norm;
	}

	public List<FeatureMatch> match(final List<Feature> a, final TileGeometry tileA, final List<Feature> b,
		final TileGeometry tileB)
	{
		return match(new FeatureIndex(a), tileA, new FeatureIndex(b), tileB);
	}

	/** Matches of B's features to A's (A fixed), ordered by A's feature index. */
	public List<FeatureMatch> match(final FeatureIndex a, final TileGeometry tileA, final FeatureIndex b,
		final TileGeometry tileB)
	{
		final int[] best = new int[a.n], dist = new int[a.n];
		final Search forward = new Search(a, tileA, b, tileB);
		// A's features in its own grid order, so consecutive searches touch neighbouring cells of B
		final int[] visit = a.grid(window).order;
		try (Parallel par = new Parallel(threads)) {
			par.forEach(a.n, MIN_CHUNK, (from, to) -> {
				final double[] p = new double[2];
				for (int k = from; k < to; k++) {
					final int i = visit[k];
					best[i] = forward.best(i, p, dist);
				}
			});
			if (mutual) {
				final Search backward = new Search(b, tileB, a, tileA);
				par.forEach(a.n, MIN_CHUNK, (from, to) -> {
					final double[] p = new double[2];
					for (int k = from; k < to; k++) {
						final int i = visit[k];
						if (best[i] >= 0 && backward.beaten(best[i], i, dist[i], p)) best[i] = -1;
					}
				});
			}
		}
		final List<FeatureMatch> out = new ArrayList<>();
		for (int i = 0; i < a.n; i++)
			if (best[i] >= 0) out.add(new FeatureMatch(i, best[i], dist[i]));
		return out;
	}

	/** Matches of every listed pair; pairs refer to tile indices in {@code tiles} and {@code features}. */
	public List<PairMatches> matchPairs(final List<Overlap> pairs, final List<TileGeometry> tiles,
		final List<FeatureIndex> features)
	{
		final List<PairMatches> out = new ArrayList<>();
		for (final Overlap o : pairs) {
			final int i = o.index(0), j = o.index(1);
			out.add(new PairMatches(i, j, match(features.get(i), tiles.get(i), features.get(j), tiles.get(j))));
		}
		return out;
	}

	/** The window search from one feature index into another; stateless, so threads can share it. */
	private final class Search {

		final FeatureIndex from, to;
		final TileGeometry tileFrom, tileTo;
		final FeatureIndex.Grid grid;
		final double r2;
		final int t2;
		final double ratio2;

		Search(final FeatureIndex from, final TileGeometry tileFrom, final FeatureIndex to,
			final TileGeometry tileTo)
		{
			this.from = from;
			this.to = to;
			this.tileFrom = tileFrom;
			this.tileTo = tileTo;
			grid = to.grid(window);
			r2 = window * window;
			t2 = maxDistanceSquared(norm);
			ratio2 = ratio * ratio;
		}

		/** Predicted position of feature i in the other tile, into p; false when no candidate can be near. */
		private boolean predict(final int i, final double[] p) {
			tileFrom.toWorld(from.x[i], from.y[i], p);
			tileTo.toLocal(p[0], p[1], p);
			return to.n > 0 && grid.touches(p[0], p[1], window);
		}

		/** Index in {@code to} of the closest descriptor within the window, or -1; its d^2 into dist[i]. */
		int best(final int i, final double[] p, final int[] dist) {
			if (!predict(i, p)) return -1;
			final double px = p[0], py = p[1];
			final int c0 = grid.col(px - window), c1 = grid.col(px + window);
			final int r0 = grid.row(py - window), r1 = grid.row(py + window);
			final byte[] mine = from.descriptors, theirs = grid.sd;
			int bestJ = -1, bestD = Integer.MAX_VALUE, second = Integer.MAX_VALUE;
			for (int r = r0; r <= r1; r++) {
				final int k0 = grid.start[grid.cellIndex(c0, r)], k1 = grid.start[grid.cellIndex(c1, r) + 1];
				for (int k = k0; k < k1; k++) {
					final double dx = grid.sx[k] - px, dy = grid.sy[k] - py;
					if (dx * dx + dy * dy > r2) continue;
					// without the ratio test only a value below min(best, t^2) matters
					final int bound = ratio2 > 0 ? second : Math.min(bestD, t2);
					final int d = FeatureIndex.distanceSquared(mine, i, theirs, k, bound);
					final int j = grid.order[k];
					if (d < bestD || (d == bestD && j < bestJ)) {
						second = bestD;
						bestD = d;
						bestJ = j;
					}
					else if (d < second) second = d;
				}
			}
			if (bestJ < 0 || bestD > t2) return -1;
			if (ratio2 > 0 && second != Integer.MAX_VALUE && !(bestD < ratio2 * second)) return -1;
			dist[i] = bestD;
			return bestJ;
		}

		/**
		 * Mutual check from the other side: true when some feature of {@code to} other than partner lies within
		 * the window of feature i's prediction and is closer than d2 (or as close with a smaller index). The
		 * partner's own distance is known, so only rivals are computed, each stopping at d2.
		 */
		boolean beaten(final int i, final int partner, final int d2, final double[] p) {
			if (!predict(i, p)) return false;
			final double px = p[0], py = p[1];
			final int c0 = grid.col(px - window), c1 = grid.col(px + window);
			final int r0 = grid.row(py - window), r1 = grid.row(py + window);
			final byte[] mine = from.descriptors, theirs = grid.sd;
			for (int r = r0; r <= r1; r++) {
				final int k0 = grid.start[grid.cellIndex(c0, r)], k1 = grid.start[grid.cellIndex(c1, r) + 1];
				for (int k = k0; k < k1; k++) {
					final int j = grid.order[k];
					if (j == partner) continue;
					final double dx = grid.sx[k] - px, dy = grid.sy[k] - py;
					if (dx * dx + dy * dy > r2) continue;
					final int d = FeatureIndex.distanceSquared(mine, i, theirs, k, d2);
					if (d < d2 || (d == d2 && j < partner)) return true;
				}
			}
			return false;
		}
	}

	/**
	 * The largest integer d^2 with distance sqrt(d^2) &lt; t: ceil(t^2) - 1 with t^2 exact. In doubles t * t rounds
	 * (t = Math.sqrt(17) is above the root, yet t * t == 17 left out d^2 = 17) or underflows (t below 1e-154 gave
	 * -1, no match even for equal descriptors).
	 */
	static int maxDistanceSquared(final double t) {
		if (!(t > 0)) return -1;
		if (t >= 1e5) return Integer.MAX_VALUE - 1; // beyond any descriptor distance (128 * 255^2 < 1e7)
		final java.math.BigDecimal exact = new java.math.BigDecimal(t).pow(2);
		return exact.setScale(0, java.math.RoundingMode.CEILING).intValueExact() - 1;
	}

	/** Convenience: the position B's feature j is predicted at in A's frame minus A's feature i (px). */
	public static double[] predictionError(final FeatureIndex a, final TileGeometry tileA, final int i,
		final FeatureIndex b, final TileGeometry tileB, final int j)
	{
		final double[] p = new double[2];
		tileA.toWorld(a.x[i], a.y[i], p);
		tileB.toLocal(p[0], p[1], p);
		return new double[] { b.x[j] - p[0], b.y[j] - p[1] };
	}

	@Override
	public String toString() {
		return "window " + window + " px, norm " + norm + (ratio > 0 ? ", ratio " + ratio : "") + (mutual
			? ", mutual best" : "");
	}
}
