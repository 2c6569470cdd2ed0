package org.overlaplens.fit;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.overlaplens.OverlapLensException;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.TilePlacement;

/**
 * The fit's one form of the matches: pairwise correspondences as flat arrays with the tiles indexed (the
 * fixed tile is index 0, then tiles in order of first appearance), the tiles' initial offsets and the checks
 * that the data can place every tile. {@link ReprojectionProblem} and {@link Tracks} read these arrays.
 */
final class IndexedMatches {

	final List<String> ids;
	final int width, height;
	final double[][] offsets;
	final int[] ta, tb;
	final double[] xa, ya, xb, yb;
	/** Tiles whose placement stays at its initial offset: the fixed tile (index 0) and any further anchors. */
	final boolean[] anchor;
	/** Rows dropped as exact repeats before these matches were built ({@link DegenerateMatches}). */
	int repeats;
	/** Lines about the data for the fit's warnings. */
	final List<String> notes = new ArrayList<>();

	private IndexedMatches(final List<String> ids, final int width, final int height, final double[][] offsets,
		final int[] ta, final double[] xa, final double[] ya, final int[] tb, final double[] xb, final double[] yb)
	{
		this.ids = ids;
		this.anchor = new boolean[ids.size()];
		this.anchor[0] = true;
		this.width = width;
		this.height = height;
		this.offsets = offsets;
		this.ta = ta;
		this.tb = tb;
		this.xa = xa;
		this.ya = ya;
		this.xb = xb;
		this.yb = yb;
	}

	static IndexedMatches of(final List<PointMatch> matches, final Map<String, int[]> tileSizes,
		final Map<String, double[]> initialOffsets, final String fixedTile)
	{
		return of(matches, tileSizes, initialOffsets, fixedTile, java.util.Collections.<String> emptyList());
	}

	/**
	 * With further fixed tiles: one per montage that no match links to the fixed tile's (e.g. the other
	 * layers of a project), so that each has its own gauge.
	 */
	static IndexedMatches of(final List<PointMatch> matches, final Map<String, int[]> tileSizes,
		final Map<String, double[]> initialOffsets, final String fixedTile, final java.util.Collection<String> alsoFixed)
	{
		final Map<String, Integer> index = new LinkedHashMap<>();
		index.put(fixedTile, 0);
		boolean fixedSeen = false;
		for (final PointMatch m : matches) {
			if (m.tileA.equals(m.tileB)) throw new OverlapLensException("a match pairs tile '" + m.tileA +
				"' with itself: " + m);
			for (final String t : new String[] { m.tileA, m.tileB }) {
				if (!index.containsKey(t)) index.put(t, index.size());
				if (t.equals(fixedTile)) fixedSeen = true;
			}
		}
		if (!fixedSeen) throw new OverlapLensException("the fixed tile '" + fixedTile + "' has no matches");
		final List<String> ids = new ArrayList<>(index.keySet());
		int w = -1, h = -1;
		final double[][] off = new double[ids.size()][];
		for (int t = 0; t < ids.size(); t++) {
			final String id = ids.get(t);
			final int[] s = tileSizes.get(id);
			if (s == null) throw new OverlapLensException("no tile size for tile '" + id + "'");
			if (w < 0) {
				w = s[0];
				h = s[1];
			}
			else if (s[0] != w || s[1] != h) throw new OverlapLensException("tile '" + id + "' is " + s[0] + "x" + s[1] +
				" but tile '" + ids.get(0) + "' is " + w + "x" + h + ": one lens model needs one camera frame");
			final double[] o = initialOffsets.get(id);
			if (o == null) throw new OverlapLensException("no initial offset for tile '" + id + "'");
			off[t] = o.clone();
		}
		final int n = matches.size();
		final int[] ta = new int[n], tb = new int[n];
		final double[] xa = new double[n], ya = new double[n], xb = new double[n], yb = new double[n];
		for (int i = 0; i < n; i++) {
			final PointMatch m = matches.get(i);
			ta[i] = index.get(m.tileA);
			tb[i] = index.get(m.tileB);
			xa[i] = m.xa;
			ya[i] = m.ya;
			xb[i] = m.xb;
			yb[i] = m.yb;
		}
		final IndexedMatches d = new IndexedMatches(ids, w, h, off, ta, xa, ya, tb, xb, yb);
		for (final String t : alsoFixed) {
			final Integer i = index.get(t);
			if (i == null) throw new OverlapLensException("the fixed tile '" + t + "' has no matches");
			d.anchor[i] = true;
		}
		d.checkConnected();
		return d;
	}

	/** The same tiles, offsets and anchors with only the given rows of the matches ({@link MatchSubsample}). */
	IndexedMatches subset(final int[] rows) {
		final int n = rows.length;
		final int[] sa = new int[n], sb = new int[n];
		final double[] sxa = new double[n], sya = new double[n], sxb = new double[n], syb = new double[n];
		for (int k = 0; k < n; k++) {
			final int i = rows[k];
			sa[k] = ta[i];
			sb[k] = tb[i];
			sxa[k] = xa[i];
			sya[k] = ya[i];
			sxb[k] = xb[i];
			syb[k] = yb[i];
		}
		final IndexedMatches d = new IndexedMatches(ids, width, height, offsets, sa, sxa, sya, sb, sxb, syb);
		System.arraycopy(anchor, 0, d.anchor, 0, anchor.length);
		d.repeats = repeats;
		d.checkConnected();
		return d;
	}

	/** Every tile must reach a fixed tile through matched pairs with at least 3 matches each. */
	private void checkConnected() {
		final int nt = ids.size();
		final int[][] count = new int[nt][nt];
		final int[] perTile = new int[nt];
		for (int i = 0; i < ta.length; i++) {
			count[ta[i]][tb[i]]++;
			count[tb[i]][ta[i]]++;
			perTile[ta[i]]++;
			perTile[tb[i]]++;
		}
		final boolean[] seen = new boolean[nt];
		final java.util.ArrayDeque<Integer> queue = new java.util.ArrayDeque<>();
		for (int t = 0; t < nt; t++) if (anchor[t]) {
			seen[t] = true;
			queue.add(t);
		}
		while (!queue.isEmpty()) {
			final int t = queue.poll();
			for (int u = 0; u < nt; u++) if (!seen[u] && count[t][u] >= 3) {
				seen[u] = true;
				queue.add(u);
			}
		}
		for (int t = 0; t < nt; t++) if (!seen[t]) {
			int best = 0, partner = -1;
			for (int u = 0; u < nt; u++) if (u != t && count[t][u] > best) {
				best = count[t][u];
				partner = u;
			}
			throw new OverlapLensException("too few matches to place tile '" + ids.get(t) + "': " +
				(partner < 0 ? "it has none" : "its best pair ('" + ids.get(t) + "', '" + ids.get(partner) +
					"') has " + best) + "; each tile needs at least 3 matches with a tile connected to the fixed tile '" +
				ids.get(0) + "'");
		}
	}

	void requireEnough(final int unknowns, final String family, final String tileModel) {
		final int need = Math.max(10, 2 * unknowns);
		if (ta.length < need) throw new OverlapLensException("too few matches for the " + family + " model with " +
			tileModel + " tiles: found " + ta.length + (repeats > 0 ? " distinct (" + repeats +
			" " + DegenerateMatches.REPEATS + " counted once)" : "") + ", need at least " + need + " (" + unknowns + " unknowns)");
	}

	void requireInliers(final int inliers, final int unknowns, final String family) {
		final int need = Math.max(10, unknowns + 5);
		if (inliers < need) throw new OverlapLensException("too few consistent matches for the " + family +
			" model: " + inliers + " of " + ta.length + " survive outlier rejection, need at least " + need);
	}

	double[][] initialPlacements(final TilePlacement kind) {
		final double[][] q = new double[ids.size()][];
		for (int t = 0; t < q.length; t++) q[t] = kind.fromOffset(offsets[t][0], offsets[t][1]);
		return q;
	}

	Tracks tracks(final boolean[] use) {
		return Tracks.build(ta, xa, ya, tb, xb, yb, use);
	}
}
