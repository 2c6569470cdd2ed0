package org.overlaplens.fit;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.overlaplens.match.PointMatch;

/**
 * The tiles {@code --model auto} and {@code --tile-model auto} choose on when a layer has many (issue 32): every
 * tile shares the one lens, so a few blocks of neighbouring tiles spread over the layer see the same camera frame
 * as all of them, and the choice (dozens of fits and refits) costs what it costs on a small montage. Then the
 * chosen candidate is fitted to all tiles ({@link ModelSelection}). Up to {@link #MAX_TILES} tiles the choice
 * uses them all. Otherwise {@link #BLOCKS} blocks of {@link #BLOCK_TILES} tiles: each block is the tiles nearest
 * (by montage position, within one connected montage) to the tile nearest one of five points of the layer's
 * bounding box (its centre and the centres of its quadrants). Each connected group of the chosen tiles gets its
 * own fixed tile (its first), as separately matched montages do. No random choice: the blocks follow from the
 * positions; ties go to the earlier tile.
 */
final class RepresentativeTiles {

	/** Most tiles the choice uses them all on. */
	static final int MAX_TILES = 64;
	/** Blocks and tiles per block (3 x 3 in a grid) of the representative set. */
	static final int BLOCKS = 5, BLOCK_TILES = 9;
	/** The blocks' centres as fractions of the layer's bounding box: its centre and its quadrants'. */
	private static final double[][] CENTRES = { { 0.5, 0.5 }, { 0.25, 0.25 }, { 0.75, 0.25 }, { 0.25, 0.75 }, {
		0.75, 0.75 } };

	/** The matches the choice runs on (the input itself when it uses every tile). */
	final IndexedMatches matches;
	/** Tiles chosen on, and tiles there are. */
	final int tiles, of;
	/** Blocks of the representative set; 0 when every tile is used. */
	final int blocks;

	private RepresentativeTiles(final IndexedMatches matches, final int tiles, final int of, final int blocks) {
		this.matches = matches;
		this.tiles = tiles;
		this.of = of;
		this.blocks = blocks;
	}

	boolean all() {
		return blocks == 0;
	}

	/** result.json's {@code model_choice.tiles}: what the choice ran on and what the final fit did. */
	Map<String, Object> toJson() {
		final Map<String, Object> m = new LinkedHashMap<>();
		m.put("chosen_on", all() ? "all tiles" : "representative tiles");
		m.put("tiles", tiles);
		m.put("of", of);
		if (!all()) {
			m.put("blocks", blocks);
			m.put("tiles_per_block", BLOCK_TILES);
			m.put("final_fit", "the chosen model and tile model on all tiles");
		}
		return m;
	}

	/** The representative set of d (d itself when it has at most {@link #MAX_TILES} tiles). */
	static RepresentativeTiles of(final IndexedMatches d) {
		final int nt = d.ids.size();
		if (nt <= MAX_TILES) return new RepresentativeTiles(d, nt, nt, 0);
		final int[] component = components(d, null);
		final double[] cx = new double[nt], cy = new double[nt];
		double x0 = Double.POSITIVE_INFINITY, x1 = Double.NEGATIVE_INFINITY, y0 = x0, y1 = x1;
		for (int t = 0; t < nt; t++) {
			cx[t] = d.offsets[t][0] + 0.5 * d.width;
			cy[t] = d.offsets[t][1] + 0.5 * d.height;
			x0 = Math.min(x0, cx[t]);
			x1 = Math.max(x1, cx[t]);
			y0 = Math.min(y0, cy[t]);
			y1 = Math.max(y1, cy[t]);
		}
		final boolean[] chosen = new boolean[nt];
		int blocks = 0;
		for (final double[] f : CENTRES) {
			final int centre = nearest(cx, cy, x0 + f[0] * (x1 - x0), y0 + f[1] * (y1 - y0), chosen, component, -1);
			if (centre < 0) continue;
			blocks++;
			chosen[centre] = true;
			for (int k = 1; k < BLOCK_TILES; k++) {
				final int t = nearest(cx, cy, cx[centre], cy[centre], chosen, component, component[centre]);
				if (t < 0) break;
				chosen[t] = true;
			}
		}
		final List<PointMatch> kept = new ArrayList<>();
		final boolean[] use = new boolean[d.ta.length];
		for (int i = 0; i < d.ta.length; i++) use[i] = chosen[d.ta[i]] && chosen[d.tb[i]];
		// each connected group of the chosen tiles (pairs of 3 or more matches, as IndexedMatches asks) is a montage
		// of its own, fixed by its first tile; matches between groups and tiles left alone are dropped
		final int[] group = components(d, use);
		final Map<Integer, String> anchors = new LinkedHashMap<>();
		final int[] size = new int[nt];
		for (int t = 0; t < nt; t++) if (chosen[t]) size[group[t]]++;
		for (int i = 0; i < d.ta.length; i++) {
			if (!use[i] || group[d.ta[i]] != group[d.tb[i]] || size[group[d.ta[i]]] < 2) continue;
			kept.add(new PointMatch(d.ids.get(d.ta[i]), d.xa[i], d.ya[i], d.ids.get(d.tb[i]), d.xb[i], d.yb[i]));
		}
		final Map<String, int[]> sizes = new LinkedHashMap<>();
		final Map<String, double[]> offsets = new LinkedHashMap<>();
		int tiles = 0;
		for (int t = 0; t < nt; t++) if (chosen[t] && size[group[t]] >= 2) {
			sizes.put(d.ids.get(t), new int[] { d.width, d.height });
			offsets.put(d.ids.get(t), d.offsets[t]);
			anchors.putIfAbsent(group[t], d.ids.get(t));
			tiles++;
		}
		if (anchors.isEmpty()) return new RepresentativeTiles(d, nt, nt, 0);
		final List<String> fixed = new ArrayList<>(anchors.values());
		final IndexedMatches s = IndexedMatches.of(kept, sizes, offsets, fixed.get(0), fixed.subList(1, fixed.size()));
		s.repeats = d.repeats;
		s.notes.addAll(d.notes);
		return new RepresentativeTiles(s, tiles, nt, blocks);
	}

	/** The unchosen tile (of the given component, unless -1) nearest (x, y); -1 when none is left. */
	private static int nearest(final double[] cx, final double[] cy, final double x, final double y,
		final boolean[] chosen, final int[] component, final int in)
	{
		int best = -1;
		double bd = Double.POSITIVE_INFINITY;
		for (int t = 0; t < cx.length; t++) {
			if (chosen[t] || in >= 0 && component[t] != in) continue;
			final double dd = (cx[t] - x) * (cx[t] - x) + (cy[t] - y) * (cy[t] - y);
			if (dd < bd) {
				bd = dd;
				best = t;
			}
		}
		return best;
	}

	/** Connected components of the tiles over pairs with at least 3 (used) matches; labels are tile indices. */
	private static int[] components(final IndexedMatches d, final boolean[] use) {
		final int nt = d.ids.size();
		final Map<Long, Integer> count = new LinkedHashMap<>();
		for (int i = 0; i < d.ta.length; i++) if (use == null || use[i]) {
			final int a = Math.min(d.ta[i], d.tb[i]), b = Math.max(d.ta[i], d.tb[i]);
			count.merge((long) a * nt + b, 1, Integer::sum);
		}
		final int[] parent = new int[nt];
		for (int t = 0; t < nt; t++) parent[t] = t;
		for (final Map.Entry<Long, Integer> e : count.entrySet()) if (e.getValue() >= 3) {
			final int a = root(parent, (int) (e.getKey() / nt)), b = root(parent, (int) (e.getKey() % nt));
			if (a != b) parent[Math.max(a, b)] = Math.min(a, b);
		}
		final int[] label = new int[nt];
		for (int t = 0; t < nt; t++) label[t] = root(parent, t);
		return label;
	}

	private static int root(final int[] parent, int t) {
		while (parent[t] != t) t = parent[t] = parent[parent[t]];
		return t;
	}
}
