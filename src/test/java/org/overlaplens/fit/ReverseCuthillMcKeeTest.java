package org.overlaplens.fit;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;

class ReverseCuthillMcKeeTest {

	/** A cols x rows grid with its diagonals (a montage's tile graph), nodes numbered in a scrambled order. */
	private static int[][] grid(final int cols, final int rows, final int[] label) {
		final int n = cols * rows;
		final List<List<Integer>> adj = new ArrayList<>();
		for (int i = 0; i < n; i++) adj.add(new ArrayList<>());
		for (int r = 0; r < rows; r++) for (int c = 0; c < cols; c++)
			for (int dr = 0; dr <= 1; dr++) for (int dc = -1; dc <= 1; dc++) {
				if (dr == 0 && dc <= 0) continue;
				final int r2 = r + dr, c2 = c + dc;
				if (r2 >= rows || c2 < 0 || c2 >= cols) continue;
				final int a = label[r * cols + c], b = label[r2 * cols + c2];
				adj.get(a).add(b);
				adj.get(b).add(a);
			}
		final int[][] out = new int[n][];
		for (int i = 0; i < n; i++) out[i] = adj.get(i).stream().mapToInt(Integer::intValue).toArray();
		return out;
	}

	private static int bandwidth(final int[][] adj, final int[] order) {
		final int[] rank = new int[order.length];
		for (int k = 0; k < order.length; k++) rank[order[k]] = k;
		int bw = 0;
		for (int i = 0; i < adj.length; i++) for (final int j : adj[i]) bw = Math.max(bw, Math.abs(rank[i] - rank[j]));
		return bw;
	}

	@Test
	void aScrambledGridGetsABandAboutItsShorterSide() {
		final int cols = 30, rows = 12, n = cols * rows;
		final int[] label = new int[n];
		for (int i = 0; i < n; i++) label[i] = (int) ((i * 97L) % n); // 97 is prime to 360: a permutation
		final int[][] adj = grid(cols, rows, label);
		final int[] identity = new int[n];
		for (int i = 0; i < n; i++) identity[i] = i;
		final int[] order = ReverseCuthillMcKee.order(adj);
		final boolean[] seen = new boolean[n];
		for (final int v : order) seen[v] = true;
		for (final boolean s : seen) assertTrue(s, "a permutation");
		final int bw = bandwidth(adj, order);
		assertTrue(bw <= 2 * rows + 2, "bandwidth " + bw + " for a grid " + rows + " tiles high");
		assertTrue(bandwidth(adj, identity) > 5 * bw, "the scrambled numbering's bandwidth is large");
		assertArrayEquals(order, ReverseCuthillMcKee.order(adj), "deterministic");
	}

	@Test
	void separateComponentsAndLoneNodesAreAllOrdered() {
		final int[][] adj = { { 1 }, { 0 }, {}, { 4 }, { 3 } };
		final int[] order = ReverseCuthillMcKee.order(adj);
		assertEquals(5, java.util.Arrays.stream(order).distinct().count());
	}
}
