package org.overlaplens.fit;

import java.util.ArrayDeque;
import java.util.Arrays;

/**
 * The reverse Cuthill-McKee ordering of a graph (the tiles, linked where they share matches): breadth-first from
 * a peripheral node, neighbours by increasing degree, then reversed. It keeps linked nodes close in the order, so
 * the envelope of the normal matrix ({@link EnvelopeMatrix}) is a band about one level of the search wide (for a
 * grid montage, its shorter side), and reversing shrinks the envelope further. Deterministic: ties go to the lower
 * index; each connected component is ordered after the previous one.
 */
final class ReverseCuthillMcKee {

	private ReverseCuthillMcKee() {}

	/**
	 * @param adjacency per node, its neighbours (no self links; duplicates allowed)
	 * @return order[k] = the node at position k
	 */
	static int[] order(final int[][] adjacency) {
		final int n = adjacency.length;
		final int[][] adj = new int[n][];
		for (int i = 0; i < n; i++) {
			final int self = i;
			adj[i] = Arrays.stream(adjacency[i]).filter(j -> j != self).distinct().toArray();
		}
		final int[] degree = new int[n];
		for (int i = 0; i < n; i++) degree[i] = adj[i].length;
		final boolean[] seen = new boolean[n];
		final int[] order = new int[n];
		int filled = 0;
		for (int s = 0; s < n; s++) {
			if (seen[s]) continue;
			final int root = peripheral(adj, degree, s);
			final ArrayDeque<Integer> queue = new ArrayDeque<>();
			queue.add(root);
			seen[root] = true;
			while (!queue.isEmpty()) {
				final int v = queue.poll();
				order[filled++] = v;
				final Integer[] next = Arrays.stream(adj[v]).filter(j -> !seen[j]).boxed().toArray(Integer[]::new);
				Arrays.sort(next, (a, b) -> degree[a] != degree[b] ? Integer.compare(degree[a], degree[b]) : Integer
					.compare(a, b));
				for (final int j : next) {
					seen[j] = true;
					queue.add(j);
				}
			}
		}
		for (int i = 0, j = n - 1; i < j; i++, j--) {
			final int t = order[i];
			order[i] = order[j];
			order[j] = t;
		}
		return order;
	}

	/**
	 * A pseudo-peripheral node of start's component (George and Liu): repeatedly the node of least degree in the
	 * last level of a breadth-first search, while the search grows deeper.
	 */
	private static int peripheral(final int[][] adj, final int[] degree, final int start) {
		int root = start, depth = -1;
		for (int round = 0; round < 8; round++) {
			final int[] level = levels(adj, root);
			int max = 0;
			for (final int l : level) max = Math.max(max, l);
			if (max <= depth) break;
			depth = max;
			int best = -1;
			for (int i = 0; i < level.length; i++)
				if (level[i] == max && (best < 0 || degree[i] < degree[best])) best = i;
			root = best;
		}
		return root;
	}

	/** Breadth-first levels from root (-1: not reached). */
	private static int[] levels(final int[][] adj, final int root) {
		final int[] level = new int[adj.length];
		Arrays.fill(level, -1);
		final ArrayDeque<Integer> queue = new ArrayDeque<>();
		level[root] = 0;
		queue.add(root);
		while (!queue.isEmpty()) {
			final int v = queue.poll();
			for (final int j : adj[v]) if (level[j] < 0) {
				level[j] = level[v] + 1;
				queue.add(j);
			}
		}
		return level;
	}
}
