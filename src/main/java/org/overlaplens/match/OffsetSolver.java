package org.overlaplens.match;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.List;

/**
 * Makes the pairwise translation corrections of a layer consistent: tile shifts c (world px) with the
 * fixed tile at 0 that best satisfy c_b - c_a = e_ab for every reliable pair estimate, in the
 * least-squares sense weighted by each estimate's support. With a chain of pairs this is the chain; with
 * loops (the 2x2 block has six pairs) it spreads the disagreement instead of trusting one path.
 */
public final class OffsetSolver {

	private OffsetSolver() {}

	/**
	 * @param a, b tile indices of each pair (b was shifted by estimate e to fit a)
	 * @param minSupport estimates with less support (see {@link TranslationEstimate#isReliable}) are ignored
	 * @return per tile {dx, dy} to apply ({@code tile.shifted(dx, dy)}), null for tiles that no chain of
	 *         reliable pairs connects to the fixed tile
	 */
	public static double[][] solve(final int tiles, final int fixed, final int[] a, final int[] b,
		final List<TranslationEstimate> e, final int minSupport)
	{
		return solve(tiles, fixed, a, b, e, minSupport, -1);
	}

	/**
	 * Pairs whose estimate disagrees with the solution by more than this (px): more than the few px by which
	 * distortion makes the translations of a loop's overlaps differ, less than any period a specimen that
	 * fools the histogram has (a calibration grating's is 50 px or more at usual magnifications).
	 */
	public static final double LOOP_TOLERANCE = 8;

	/** What {@link #consistent} found. */
	public static final class Solution {
		/** As {@link #solve}: per tile {dx, dy}, or null. */
		public final double[][] shift;
		/** The estimates used: ambiguous ones possibly with another of their peaks chosen. */
		public final List<TranslationEstimate> estimates;
		/** Pairs whose chosen peak was replaced by one the rest of the layer agrees with. */
		public final List<Integer> switched = new ArrayList<>();
		/**
		 * Reliable pairs that disagree with the solution by more than LOOP_TOLERANCE: those its loops outvoted
		 * (left out of the solution) and those in {@link #unresolved}.
		 */
		public final List<Integer> inconsistent = new ArrayList<>();
		/**
		 * Disagreeing pairs that no single pair's leaving-out explains (loops that do not close, and no way to
		 * tell which pair is wrong): an ambiguity the caller must refuse rather than place tiles by.
		 */
		public final List<Integer> unresolved = new ArrayList<>();

		Solution(final double[][] shift, final List<TranslationEstimate> estimates) {
			this.shift = shift;
			this.estimates = estimates;
		}
	}

	/**
	 * {@link #solve}, then the second cue for ambiguous estimates (a periodic specimen): where the layer has
	 * loops, an ambiguous pair takes the one of its peaks that the solution without it predicts, if that
	 * peak is closer to the prediction than the chosen one by more than LOOP_TOLERANCE. Then every reliable
	 * pair that still disagrees with the solution is listed, so the caller can say so.
	 */
	public static Solution consistent(final int tiles, final int fixed, final int[] a, final int[] b,
		final List<TranslationEstimate> e, final int minSupport)
	{
		final List<TranslationEstimate> est = new ArrayList<>(e);
		final List<Integer> switched = new ArrayList<>();
		for (int k = 0; k < est.size(); k++) {
			final TranslationEstimate ek = est.get(k);
			if (!ek.isAmbiguous() || !ek.isReliable(minSupport)) continue;
			final double[][] without = solve(tiles, fixed, a, b, est, minSupport, k);
			if (without[a[k]] == null || without[b[k]] == null) continue; // no loop through this pair
			final double px = without[b[k]][0] - without[a[k]][0], py = without[b[k]][1] - without[a[k]][1];
			double best = Math.hypot(ek.dx - px, ek.dy - py);
			int pick = -1;
			for (int j = 0; j < ek.alternatives.size(); j++) {
				final double[] alt = ek.alternatives.get(j);
				final double d = Math.hypot(alt[0] - px, alt[1] - py);
				if (d < best - LOOP_TOLERANCE) {
					best = d;
					pick = j;
				}
			}
			if (pick >= 0) {
				est.set(k, ek.choosing(pick));
				switched.add(k);
			}
		}
		// loops must close: while reliable pairs disagree with the solution, leave out the one pair (in a loop,
		// so no tile loses its place) whose leaving-out makes the most of the others agree - the one the rest of
		// its loops outvote, whatever its support (the hunt: a corner pair with 76 votes a period off pulled a
		// tile half a period away against two pairs of 389 and 305); a tie between such pairs is an ambiguity
		// no single pair explains, and stays unresolved
		final boolean[] off = new boolean[est.size()];
		for (int round = 0; round < est.size(); round++) {
			final double[][] sh = solve(tiles, fixed, a, b, est, minSupport, off);
			final List<Integer> bad = disagreeing(sh, a, b, est, minSupport, off);
			if (bad.isEmpty()) break;
			final int placed = placed(sh);
			int best = -1, bestBad = bad.size(), ties = 0;
			double bestGap = -1;
			for (final int k : bad) {
				off[k] = true;
				final double[][] sh2 = solve(tiles, fixed, a, b, est, minSupport, off);
				final int nb = disagreeing(sh2, a, b, est, minSupport, off).size();
				off[k] = false;
				if (placed(sh2) < placed) continue; // no loop through it
				// how far the rest places b from a, against this pair's own estimate
				final double gap = Math.hypot(sh2[b[k]][0] - sh2[a[k]][0] - est.get(k).dx, sh2[b[k]][1] - sh2[a[k]][1] -
					est.get(k).dy);
				if (nb < bestBad || nb == bestBad && best >= 0 && gap > bestGap + LOOP_TOLERANCE) {
					best = k;
					bestBad = nb;
					bestGap = gap;
					ties = 0;
				}
				else if (best >= 0 && nb == bestBad && Math.abs(gap - bestGap) <= LOOP_TOLERANCE) ties++;
			}
			if (best < 0 || ties > 0) break;
			off[best] = true;
		}
		final Solution s = new Solution(solve(tiles, fixed, a, b, est, minSupport, off), est);
		s.switched.addAll(switched);
		for (int k = 0; k < est.size(); k++) {
			final TranslationEstimate ek = est.get(k);
			if (!ek.isReliable(minSupport) || s.shift[a[k]] == null || s.shift[b[k]] == null) continue;
			final double rx = s.shift[b[k]][0] - s.shift[a[k]][0] - ek.dx, ry = s.shift[b[k]][1] - s.shift[a[k]][1] - ek.dy;
			if (Math.hypot(rx, ry) > LOOP_TOLERANCE) {
				s.inconsistent.add(k);
				if (!off[k]) s.unresolved.add(k);
			}
		}
		return s;
	}

	/** Reliable pairs in use whose estimate disagrees with the shifts by more than LOOP_TOLERANCE. */
	private static List<Integer> disagreeing(final double[][] sh, final int[] a, final int[] b,
		final List<TranslationEstimate> est, final int minSupport, final boolean[] off)
	{
		final List<Integer> out = new ArrayList<>();
		for (int k = 0; k < est.size(); k++) {
			final TranslationEstimate ek = est.get(k);
			if (off[k] || !ek.isReliable(minSupport) || sh[a[k]] == null || sh[b[k]] == null) continue;
			if (Math.hypot(sh[b[k]][0] - sh[a[k]][0] - ek.dx, sh[b[k]][1] - sh[a[k]][1] - ek.dy) > LOOP_TOLERANCE) out.add(k);
		}
		return out;
	}

	private static int placed(final double[][] sh) {
		int n = 0;
		for (final double[] v : sh) if (v != null) n++;
		return n;
	}

	/** As the public solve, leaving out pair {@code skip} (-1: none). */
	private static double[][] solve(final int tiles, final int fixed, final int[] a, final int[] b,
		final List<TranslationEstimate> e, final int minSupport, final int skip)
	{
		final boolean[] off = new boolean[a.length];
		if (skip >= 0) off[skip] = true;
		return solve(tiles, fixed, a, b, e, minSupport, off);
	}

	/** As the public solve, leaving out the pairs where {@code off} is true. */
	private static double[][] solve(final int tiles, final int fixed, final int[] a, final int[] b,
		final List<TranslationEstimate> e, final int minSupport, final boolean[] off)
	{
		if (a.length != b.length || a.length != e.size()) throw new IllegalArgumentException("pair lists differ");
		// tiles reachable from the fixed one through reliable pairs
		final boolean[] reach = new boolean[tiles];
		final ArrayDeque<Integer> queue = new ArrayDeque<>();
		reach[fixed] = true;
		queue.add(fixed);
		while (!queue.isEmpty()) {
			final int t = queue.poll();
			for (int k = 0; k < a.length; k++) {
				if (off[k] || !e.get(k).isReliable(minSupport)) continue;
				final int o = a[k] == t ? b[k] : b[k] == t ? a[k] : -1;
				if (o >= 0 && !reach[o]) {
					reach[o] = true;
					queue.add(o);
				}
			}
		}
		// unknowns: the reachable tiles other than the fixed one
		final int[] var = new int[tiles];
		int n = 0;
		for (int t = 0; t < tiles; t++) var[t] = reach[t] && t != fixed ? n++ : -1;
		final double[][] m = new double[n][n];
		final double[][] rhs = new double[n][2];
		for (int k = 0; k < a.length; k++) {
			final TranslationEstimate est = e.get(k);
			if (off[k] || !est.isReliable(minSupport) || !reach[a[k]] || !reach[b[k]]) continue;
			final double w = est.support;
			final int i = var[a[k]], j = var[b[k]];
			// residual c_b - c_a - e
			if (j >= 0) {
				m[j][j] += w;
				rhs[j][0] += w * est.dx;
				rhs[j][1] += w * est.dy;
			}
			if (i >= 0) {
				m[i][i] += w;
				rhs[i][0] -= w * est.dx;
				rhs[i][1] -= w * est.dy;
			}
			if (i >= 0 && j >= 0) {
				m[i][j] -= w;
				m[j][i] -= w;
			}
		}
		final double[][] c = solveLinear(m, rhs);
		final double[][] out = new double[tiles][];
		for (int t = 0; t < tiles; t++)
			out[t] = t == fixed ? new double[] { 0, 0 } : var[t] >= 0 ? c[var[t]] : null;
		return out;
	}

	/** Gaussian elimination with partial pivoting; m is symmetric positive definite here. */
	private static double[][] solveLinear(final double[][] m, final double[][] rhs) {
		final int n = m.length;
		for (int col = 0; col < n; col++) {
			int piv = col;
			for (int r = col + 1; r < n; r++)
				if (Math.abs(m[r][col]) > Math.abs(m[piv][col])) piv = r;
			final double[] tm = m[col];
			m[col] = m[piv];
			m[piv] = tm;
			final double[] tr = rhs[col];
			rhs[col] = rhs[piv];
			rhs[piv] = tr;
			for (int r = col + 1; r < n; r++) {
				final double f = m[r][col] / m[col][col];
				if (f == 0) continue;
				for (int k = col; k < n; k++) m[r][k] -= f * m[col][k];
				rhs[r][0] -= f * rhs[col][0];
				rhs[r][1] -= f * rhs[col][1];
			}
		}
		final double[][] x = new double[n][2];
		for (int r = n - 1; r >= 0; r--)
			for (int d = 0; d < 2; d++) {
				double s = rhs[r][d];
				for (int k = r + 1; k < n; k++) s -= m[r][k] * x[k][d];
				x[r][d] = s / m[r][r];
			}
		return x;
	}
}
