package org.overlaplens.fit;

import java.util.ArrayList;
import java.util.List;

/**
 * J^T J of a {@link ReprojectionProblem} with many tiles: a match couples only the lens model and its two tiles,
 * so the placement block is block-sparse over the tile graph (a block per tile and per matched pair) and only
 * the model's rows are dense. The parameters are stored in an {@link EnvelopeMatrix}, the placements first in
 * reverse Cuthill-McKee order of the tile graph ({@link ReverseCuthillMcKee}), the model's parameters last. Its
 * Cholesky factor then eliminates the placements first: the factor's last rows are that of the Schur complement
 * S = A_mm - A_mp A_pp^-1 A_pm, the reduced lens system of bundle adjustment, and the lens block of A^-1 is
 * S^-1 exactly ({@link #covariance}). The cost of a factorisation is about (placements) x (band)^2 + (model)^2 x
 * (placements): for a grid montage of N tiles with the shorter side's sqrt(N) tiles in the band, far below the
 * pass over the matches that fills it, against (placements)^3 / 3 for the dense layout.
 */
final class TileGraphNormal implements NormalMatrix {

	/** Where each parameter of the problem sits in the envelope, and the envelope's rows (one per problem). */
	static final class Layout {
		/** pos[j]: envelope row of problem parameter j. */
		final int[] pos;
		final int[] first;
		final int model, placements;

		Layout(final ReprojectionProblem pr) {
			final int nm = pr.modelCount(), np = pr.placement.count, p = pr.parameterCount();
			final int est = (p - nm) / np;
			model = nm;
			placements = p - nm;
			final List<List<Integer>> links = new ArrayList<>();
			for (int k = 0; k < est; k++) links.add(new ArrayList<>());
			final java.util.Set<Long> seen = new java.util.HashSet<>();
			for (int i = 0; i < pr.n; i++) {
				final int ba = pr.base(pr.ta[i]), bb = pr.base(pr.tb[i]);
				if (ba < 0 || bb < 0 || ba == bb) continue;
				final int a = (ba - nm) / np, b = (bb - nm) / np;
				if (seen.add((long) Math.min(a, b) * est + Math.max(a, b))) {
					links.get(a).add(b);
					links.get(b).add(a);
				}
			}
			final int[][] adj = new int[est][];
			for (int k = 0; k < est; k++) adj[k] = links.get(k).stream().mapToInt(Integer::intValue).toArray();
			final int[] order = ReverseCuthillMcKee.order(adj), rank = new int[est];
			for (int r = 0; r < est; r++) rank[order[r]] = r;
			pos = new int[p];
			for (int j = 0; j < nm; j++) pos[j] = placements + j;
			for (int k = 0; k < est; k++) for (int c = 0; c < np; c++) pos[nm + k * np + c] = rank[k] * np + c;
			first = new int[p];
			for (int k = 0; k < est; k++) {
				int lo = rank[k];
				for (final int b : adj[k]) lo = Math.min(lo, rank[b]);
				for (int c = 0; c < np; c++) first[rank[k] * np + c] = lo * np;
			}
			// the model's rows are full (first = 0): they couple to every placement
		}
	}

	final Layout layout;
	final EnvelopeMatrix a;
	/** The damped copy that is factored. */
	private EnvelopeMatrix m;
	private double[] rhs;

	TileGraphNormal(final Layout layout) {
		this.layout = layout;
		this.a = new EnvelopeMatrix(layout.first);
	}

	/** Adds v to entry (i, j) and (j, i) of A, problem indices (one entry when i == j). */
	void add(final int i, final int j, final double v) {
		final int pi = layout.pos[i], pj = layout.pos[j];
		a.values[pi >= pj ? a.index(pi, pj) : a.index(pj, pi)] += v;
	}

	/** Stored entries: the envelope, which the factor fills and no more. */
	int stored() {
		return a.stored();
	}

	@Override
	public double diagonal(final int j) {
		final int pj = layout.pos[j];
		return a.values[a.index(pj, pj)];
	}

	@Override
	public boolean solveDamped(final double mu, final double[] d, final double[] g, final double[] x) {
		if (m == null) {
			m = a.copy();
			rhs = new double[g.length];
		}
		else System.arraycopy(a.values, 0, m.values, 0, a.values.length);
		final int[] pos = layout.pos;
		for (int j = 0; j < g.length; j++) {
			final int k = m.index(pos[j], pos[j]);
			m.values[k] += mu * d[j];
			rhs[pos[j]] = -g[j];
		}
		if (!m.factor()) return false;
		m.solve(rhs, rhs);
		for (int j = 0; j < g.length; j++) x[j] = rhs[pos[j]];
		return true;
	}

	@Override
	public double quadratic(final double[] x) {
		final int n = x.length;
		final double[] xp = new double[n], y = new double[n];
		for (int j = 0; j < n; j++) xp[layout.pos[j]] = x[j];
		a.multiply(xp, y);
		double q = 0;
		for (int j = 0; j < n; j++) q += xp[j] * y[j];
		return q;
	}

	/** The model's block of A (upper triangle and diagonal filled, as the dense layout's). */
	double[][] modelBlock() {
		final int nm = layout.model;
		final double[][] b = new double[nm][nm];
		for (int i = 0; i < nm; i++) for (int j = i; j < nm; j++) b[i][j] = a.get(layout.pos[i], layout.pos[j]);
		return b;
	}

	/**
	 * The covariance pieces of A^-1 (unit residual variance) without forming it: the model block (= S^-1), the
	 * diagonal, and the condition number of the column-normalised A. Null when A is not numerically positive
	 * definite (the caller then takes the dense pseudo-inverse).
	 */
	Covariance covariance() {
		final int p = layout.pos.length, nm = layout.model;
		final EnvelopeMatrix l = a.copy();
		if (!l.factor()) return null;
		final EnvelopeMatrix z = l.selectedInverse();
		final double[][] block = new double[nm][nm];
		for (int i = 0; i < nm; i++) for (int j = 0; j < nm; j++)
			block[i][j] = z.get(layout.pos[i], layout.pos[j]);
		final double[] variance = new double[p];
		for (int j = 0; j < p; j++) variance[j] = z.get(layout.pos[j], layout.pos[j]);
		return new Covariance(block, variance, ConditionEstimate.of(a, l));
	}
}
