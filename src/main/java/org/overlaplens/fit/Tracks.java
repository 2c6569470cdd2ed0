package org.overlaplens.fit;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * Specimen points as tracks: the set of (tile, x, y) observations of one point. Built from pairwise
 * matches by union-find on exact (tile, x, y): a feature matched to several tiles joins their
 * observations into one track (the report's 4-way points); other matches stay 2-point tracks.
 * Flat arrays, observations of track i at [start[i], start[i+1]).
 */
public final class Tracks {

	public final int[] start, tile;
	public final double[] x, y;
	/**
	 * The same tracks laid out for {@link MeanDistanceObjective}'s inner loop: the 2-observation tracks (all but the
	 * 4-way points) grouped by tile pair, group g of tiles pairTiles[2g], pairTiles[2g+1] holding pairs
	 * [pairStart[g], pairStart[g+1]) of (pxa, pya) in the first tile and (pxb, pyb) in the second; the
	 * indices of the other tracks in multi.
	 */
	final int[] pairStart, pairTiles, multi;
	final double[] pxa, pya, pxb, pyb;

	private Tracks(final int[] start, final int[] tile, final double[] x, final double[] y) {
		this.start = start;
		this.tile = tile;
		this.x = x;
		this.y = y;
		final int nt = start.length - 1;
		final Map<Long, List<Integer>> groups = new java.util.TreeMap<>();
		final List<Integer> others = new ArrayList<>();
		for (int t = 0; t < nt; t++) {
			if (start[t + 1] - start[t] != 2) {
				others.add(t);
				continue;
			}
			final long key = ((long) tile[start[t]] << 32) | (tile[start[t] + 1] & 0xffffffffL);
			groups.computeIfAbsent(key, k -> new ArrayList<>()).add(t);
		}
		final int np = nt - others.size();
		pairStart = new int[groups.size() + 1];
		pairTiles = new int[2 * groups.size()];
		pxa = new double[np];
		pya = new double[np];
		pxb = new double[np];
		pyb = new double[np];
		int g = 0, i = 0;
		for (final List<Integer> members : groups.values()) {
			pairStart[g] = i;
			pairTiles[2 * g] = tile[start[members.get(0)]];
			pairTiles[2 * g + 1] = tile[start[members.get(0)] + 1];
			for (final int t : members) {
				final int o = start[t];
				pxa[i] = x[o];
				pya[i] = y[o];
				pxb[i] = x[o + 1];
				pyb[i] = y[o + 1];
				i++;
			}
			g++;
		}
		pairStart[g] = i;
		multi = new int[others.size()];
		for (int k = 0; k < multi.length; k++) multi[k] = others.get(k);
	}

	public int count() {
		return start.length - 1;
	}

	private static final class Key {
		final int t;
		final long xb, yb;

		Key(final int t, final double x, final double y) {
			this.t = t;
			this.xb = Double.doubleToLongBits(x);
			this.yb = Double.doubleToLongBits(y);
		}

		@Override
		public boolean equals(final Object o) {
			if (!(o instanceof Key)) return false;
			final Key k = (Key) o;
			return k.t == t && k.xb == xb && k.yb == yb;
		}

		@Override
		public int hashCode() {
			return (int) (31 * (31 * t + (xb ^ (xb >>> 32))) + (yb ^ (yb >>> 32)));
		}
	}

	/** Tracks from matches i with ta[i], xa[i], ... where use[i] (null = all). */
	static Tracks build(final int[] ta, final double[] xa, final double[] ya, final int[] tb, final double[] xb,
		final double[] yb, final boolean[] use)
	{
		final Map<Key, Integer> ids = new HashMap<>();
		final List<Key> keys = new ArrayList<>();
		final List<int[]> edges = new ArrayList<>();
		for (int i = 0; i < ta.length; i++) {
			if (use != null && !use[i]) continue;
			final int a = id(ids, keys, new Key(ta[i], xa[i], ya[i]));
			final int b = id(ids, keys, new Key(tb[i], xb[i], yb[i]));
			edges.add(new int[] { a, b });
		}
		final int[] parent = new int[keys.size()];
		for (int i = 0; i < parent.length; i++) parent[i] = i;
		for (final int[] e : edges) {
			final int ra = find(parent, e[0]), rb = find(parent, e[1]);
			if (ra != rb) parent[Math.max(ra, rb)] = Math.min(ra, rb);
		}
		// group observations by root, in order of first appearance
		final int[] trackOf = new int[keys.size()];
		final Map<Integer, Integer> rootTrack = new HashMap<>();
		final List<List<Integer>> members = new ArrayList<>();
		for (int i = 0; i < keys.size(); i++) {
			final int root = find(parent, i);
			Integer tr = rootTrack.get(root);
			if (tr == null) {
				tr = members.size();
				rootTrack.put(root, tr);
				members.add(new ArrayList<>());
			}
			trackOf[i] = tr;
			members.get(tr).add(i);
		}
		final int[] start = new int[members.size() + 1];
		final int[] tile = new int[keys.size()];
		final double[] x = new double[keys.size()], y = new double[keys.size()];
		int o = 0;
		for (int t = 0; t < members.size(); t++) {
			start[t] = o;
			for (final int k : members.get(t)) {
				final Key key = keys.get(k);
				tile[o] = key.t;
				x[o] = Double.longBitsToDouble(key.xb);
				y[o] = Double.longBitsToDouble(key.yb);
				o++;
			}
		}
		start[members.size()] = o;
		return new Tracks(start, tile, x, y);
	}

	private static int id(final Map<Key, Integer> ids, final List<Key> keys, final Key k) {
		Integer i = ids.get(k);
		if (i == null) {
			i = keys.size();
			ids.put(k, i);
			keys.add(k);
		}
		return i;
	}

	private static int find(final int[] parent, int i) {
		while (parent[i] != i) {
			parent[i] = parent[parent[i]];
			i = parent[i];
		}
		return i;
	}
}
