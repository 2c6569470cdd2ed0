package org.overlaplens.match;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;

import org.overlaplens.sift.Feature;

/**
 * Points matched in several tiles: the connected components of the pairwise matches over nodes
 * (tile, feature index), by union-find. A track lists one feature index per tile (-1 where the tile does
 * not see it); together they are the report's M (section 4: n points x |T| tiles). A component that
 * holds two features of the same tile is contradictory (chained mismatches) and is dropped.
 */
public final class Tracks {

	private final int tiles;
	private final List<int[]> tracks;
	private final int contradictory;

	private Tracks(final int tiles, final List<int[]> tracks, final int contradictory) {
		this.tiles = tiles;
		this.tracks = Collections.unmodifiableList(tracks);
		this.contradictory = contradictory;
	}

	/**
	 * @param featureCounts number of features of each tile (tile indices as in the pair matches)
	 * @param pairs matches between tiles, any order
	 */
	public static Tracks build(final int[] featureCounts, final List<PairMatches> pairs) {
		final int t = featureCounts.length;
		final int[] base = new int[t + 1];
		for (int i = 0; i < t; i++) base[i + 1] = base[i] + featureCounts[i];
		final int[] parent = new int[base[t]];
		for (int i = 0; i < parent.length; i++) parent[i] = i;
		final boolean[] linked = new boolean[parent.length];
		for (final PairMatches pm : pairs)
			for (final FeatureMatch m : pm.matches) {
				final int u = base[pm.indexA] + m.indexA, v = base[pm.indexB] + m.indexB;
				linked[u] = linked[v] = true;
				final int ru = find(parent, u), rv = find(parent, v);
				// the smaller node is the root, so components do not depend on the order of the pairs
				if (ru < rv) parent[rv] = ru;
				else if (rv < ru) parent[ru] = rv;
			}
		// components in the order of their smallest node, i.e. by (first tile, feature index)
		final int[] slot = new int[parent.length];
		Arrays.fill(slot, -1);
		final List<int[]> all = new ArrayList<>();
		final List<Boolean> bad = new ArrayList<>();
		for (int tile = 0; tile < t; tile++)
			for (int u = base[tile]; u < base[tile + 1]; u++) {
				if (!linked[u]) continue;
				final int r = find(parent, u);
				if (slot[r] < 0) {
					slot[r] = all.size();
					final int[] tr = new int[t];
					Arrays.fill(tr, -1);
					all.add(tr);
					bad.add(Boolean.FALSE);
				}
				final int[] tr = all.get(slot[r]);
				if (tr[tile] >= 0) bad.set(slot[r], Boolean.TRUE);
				else tr[tile] = u - base[tile];
			}
		final List<int[]> good = new ArrayList<>();
		int contradictory = 0;
		for (int k = 0; k < all.size(); k++) {
			if (bad.get(k)) contradictory++;
			else good.add(all.get(k));
		}
		return new Tracks(t, good, contradictory);
	}

	private static int find(final int[] parent, int u) {
		while (parent[u] != u) {
			parent[u] = parent[parent[u]];
			u = parent[u];
		}
		return u;
	}

	public int size() {
		return tracks.size();
	}

	public int tileCount() {
		return tiles;
	}

	/** Components dropped because they held two features of one tile. */
	public int contradictory() {
		return contradictory;
	}

	/** Feature index per tile (-1 = not seen); a copy. */
	public int[] track(final int k) {
		return tracks.get(k).clone();
	}

	/** Number of tiles that see track k. */
	public int length(final int k) {
		int n = 0;
		for (final int f : tracks.get(k))
			if (f >= 0) n++;
		return n;
	}

	/** The tracks seen in at least minTiles tiles (e.g. 4 for the 4-way region of a 2x2 block). */
	public Tracks withAtLeast(final int minTiles) {
		final List<int[]> out = new ArrayList<>();
		for (int k = 0; k < tracks.size(); k++)
			if (length(k) >= minTiles) out.add(tracks.get(k));
		return new Tracks(tiles, out, contradictory);
	}

	/**
	 * The report's M: row k holds x, y of track k in each tile's raw pixels, {x_0, y_0, x_1, y_1, ...},
	 * NaN where a tile does not see it.
	 */
	public double[][] positions(final List<List<Feature>> features) {
		final double[][] m = new double[tracks.size()][2 * tiles];
		for (int k = 0; k < tracks.size(); k++) {
			final int[] tr = tracks.get(k);
			for (int t = 0; t < tiles; t++) {
				if (tr[t] < 0) {
					m[k][2 * t] = m[k][2 * t + 1] = Double.NaN;
				}
				else {
					final Feature f = features.get(t).get(tr[t]);
					m[k][2 * t] = f.x;
					m[k][2 * t + 1] = f.y;
				}
			}
		}
		return m;
	}
}
