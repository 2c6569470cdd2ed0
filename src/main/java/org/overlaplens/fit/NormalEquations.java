package org.overlaplens.fit;

import java.util.List;

import org.overlaplens.model.LensModel;
import org.overlaplens.util.Parallel;

/**
 * The weighted least-squares cost of a {@link ReprojectionProblem} and its normal equations J^T J, J^T r,
 * accumulated match by match without storing J (the Jacobian of 10^5 matches would be 4 x 10^5 rows). Each
 * row is non-zero only in the model's columns and the two tiles' placement columns, so only those are summed.
 * The weights are this object's own (robust weights, or 0/1 for a k-fold's training set): a fit on other
 * weights makes another NormalEquations over the same problem.
 * <p>
 * Same bits for any thread count: the matches are cut into chunks fixed by the match and parameter counts
 * only, each chunk sums into its own partials, and the partials are added in chunk order.
 */
final class NormalEquations {

	/** Matches per chunk of the parallel passes (at least; at most 8 chunks). */
	static final int CHUNK = 8192;

	final ReprojectionProblem problem;
	/** Per-match weight (robust weight; 0 = excluded). */
	private final double[] weight;
	/** Runs the chunks; null: one after the other on the caller's thread. */
	private final Parallel parallel;

	NormalEquations(final ReprojectionProblem problem, final double[] weight, final Parallel parallel) {
		if (weight.length != problem.n) throw new IllegalArgumentException(weight.length + " weights for " +
			problem.n + " matches");
		this.problem = problem;
		this.weight = weight.clone();
		this.parallel = parallel;
	}

	/**
	 * Problems whose estimated placement parameters are more than this get the tile graph's sparse layout
	 * ({@link TileGraphNormal}); up to it the dense one, whose bits every earlier release gave (the golden outputs'
	 * montages have at most 48). Measured on --model auto's representative tiles (45 tiles in 5 blocks, 80 to 240
	 * placement parameters): the dense Cholesky was half of the choice's time.
	 */
	static final int DENSE_LIMIT = 64;

	/** An empty J^T J in the layout the problem's size calls for ({@link #DENSE_LIMIT}). */
	NormalMatrix matrix() {
		return problem.sparse() ? new TileGraphNormal(problem.layout()) : new NormalMatrix.Dense(problem
			.parameterCount());
	}

	/** The weighted cost at theta and, when jtj is not null, J^T J into it and J^T r into jtr (any layout). */
	double at(final double[] theta, final NormalMatrix jtj, final double[] jtr) {
		if (jtj == null || jtj instanceof NormalMatrix.Dense) return at(theta, jtj == null ? null
			: ((NormalMatrix.Dense) jtj).a, jtr);
		final TileGraphNormal sparse = (TileGraphNormal) jtj;
		final LensModel model = problem.model(theta);
		final double[][] q = problem.placements(theta);
		sparse.a.setZero();
		java.util.Arrays.fill(jtr, 0);
		return penalise(theta, accumulate(model, q, 0, problem.n, null, sparse, jtr), jtr, sparse::add);
	}

	/**
	 * The weighted sum of squared residuals at theta and, when jtj is not null, J^T J (upper triangle and
	 * diagonal; the lower triangle is left alone) and J^T r. Matches with weight 0 are skipped (they add
	 * exact zeros). The problem's penalty, when it has one, is added as pseudo-residual rows L theta_m with
	 * L^T L = lambda B: cost += theta_m^T lambda B theta_m, J^T J += lambda B, J^T r += lambda B theta_m.
	 */
	double at(final double[] theta, final double[][] jtj, final double[] jtr) {
		final int n = problem.n, p = theta.length;
		final LensModel model = problem.model(theta);
		final double[][] q = problem.placements(theta);
		// Large p (many tiles) stays in one chunk: a p x p partial per chunk.
		final int chunks = p > 64 ? 1 : (int) Math.max(1, Math.min(8, n / CHUNK));
		if (chunks == 1) return penalise(theta, accumulate(model, q, 0, n, jtj, null, jtr), jtr, dense(jtj));
		final double[][][] pj = jtj == null ? null : new double[chunks][p][p];
		final double[][] pg = jtj == null ? null : new double[chunks][p];
		// one task per chunk (mapChunks over the chunk indices), each writing only its own partial sums
		final Parallel.RangeTask<Double> task = (k, end) -> accumulate(model, q, start(k, n, chunks), start(k + 1, n,
			chunks), pj == null ? null : pj[k], null, pg == null ? null : pg[k]);
		final List<Double> cost = parallel != null ? parallel.mapChunks(chunks, chunks, task) : serial(chunks, task);
		double sum = 0;
		for (int c = 0; c < chunks; c++) sum += cost.get(c);
		if (jtj != null) {
			for (int a = 0; a < p; a++) {
				java.util.Arrays.fill(jtj[a], a, p, 0);
				jtr[a] = 0;
			}
			for (int c = 0; c < chunks; c++)
				for (int a = 0; a < p; a++) {
					jtr[a] += pg[c][a];
					for (int b = a; b < p; b++) jtj[a][b] += pj[c][a][b];
				}
		}
		return penalise(theta, sum, jtr, dense(jtj));
	}

	/** Adds v to entry (a, b) of J^T J, whatever its layout. */
	private interface Entries {
		void add(int a, int b, double v);
	}

	/**
	 * cost plus the problem's penalty (none: cost itself, the same bits), its rows added to jtj (null: the cost
	 * only) and jtr.
	 */
	private double penalise(final double[] theta, final double cost, final double[] jtr, final Entries jtj) {
		final double[][] pen = problem.penalty;
		if (pen == null) return cost;
		double e = 0;
		for (int a = 0; a < pen.length; a++) {
			double g = 0;
			for (int b = 0; b < pen.length; b++) g += pen[a][b] * theta[b];
			e += theta[a] * g;
			if (jtj == null) continue;
			jtr[a] += g;
			for (int b = a; b < pen.length; b++) jtj.add(a, b, pen[a][b]);
		}
		return cost + e;
	}

	private static Entries dense(final double[][] jtj) {
		return jtj == null ? null : (a, b, v) -> jtj[a][b] += v;
	}

	private static List<Double> serial(final int chunks, final Parallel.RangeTask<Double> task) {
		final List<Double> out = new java.util.ArrayList<>(chunks);
		for (int k = 0; k < chunks; k++) out.add(task.run(k, k + 1));
		return out;
	}

	/** First match of chunk k of n matches. */
	private static int start(final int k, final int n, final int chunks) {
		return (int) ((long) n * k / chunks);
	}

	/**
	 * Cost and normal equations of matches [from, to): into jtj (dense, zeroed first) or into sparse (added to:
	 * the caller zeroes it), or neither when both are null (cost only). Each match's Jacobian rows are compact
	 * (model, tile A, tile B columns); the products are summed in the order of the dense columns either way.
	 */
	private double accumulate(final LensModel model, final double[][] q, final int from, final int to,
		final double[][] jtj, final TileGraphNormal sparse, final double[] jtr)
	{
		final ReprojectionProblem pr = problem;
		final int nm = pr.modelCount(), np = pr.placement.count;
		final ReprojectionProblem.Scratch w = pr.scratch();
		final double[] r = new double[4];
		final boolean normal = jtj != null || sparse != null;
		final double[][] jac = normal ? new double[4][nm + 2 * np] : null;
		// per non-zero column: its problem index, its column in the compact rows, and (sparse) its envelope row
		final int[] cols = new int[nm + 2 * np], compact = new int[nm + 2 * np], env = new int[nm + 2 * np],
			rowBase = new int[nm + 2 * np];
		if (jtj != null) {
			for (final double[] row : jtj) java.util.Arrays.fill(row, 0);
			java.util.Arrays.fill(jtr, 0);
		}
		final int[] segC = new int[3], segP = new int[3], segL = new int[3];
		final int[] pos = sparse == null ? null : sparse.layout.pos;
		final double[] sv = sparse == null ? null : sparse.a.values;
		double cost = 0;
		for (int i = from; i < to; i++) {
			if (weight[i] == 0) continue;
			final int ba = pr.base(pr.ta[i]), bb = pr.base(pr.tb[i]);
			pr.rows(model, q, i, weight[i], w, r, 0, jac, ba < 0 ? -1 : nm, bb < 0 ? -1 : nm + np);
			cost += r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3];
			if (!normal) continue;
			// the row's non-zero columns, ascending: the model's, then the two tiles' blocks by position
			int nc = 0;
			for (int j = 0; j < nm; j++) {
				compact[nc] = j;
				cols[nc++] = j;
			}
			final int b1 = Math.min(ba, bb), b2 = Math.max(ba, bb);
			final int c1 = b1 == ba ? nm : nm + np, c2 = b2 == ba ? nm : nm + np;
			if (b1 >= 0) for (int j = 0; j < np; j++) {
				compact[nc] = c1 + j;
				cols[nc++] = b1 + j;
			}
			if (b2 >= 0 && b2 != b1) for (int j = 0; j < np; j++) {
				compact[nc] = c2 + j;
				cols[nc++] = b2 + j;
			}
			if (jtj != null) {
				// dense: the non-zero columns are up to 3 contiguous segments (model, the lower tile, the higher),
				// so the inner loops run over contiguous ranges (which the JIT vectorises); each element of J^T J
				// gets the same products in the same order as column by column, so the same bits
				int ns = 0;
				segC[ns] = 0;
				segP[ns] = 0;
				segL[ns++] = nm;
				if (b1 >= 0) {
					segC[ns] = c1;
					segP[ns] = b1;
					segL[ns++] = np;
				}
				if (b2 >= 0 && b2 != b1) {
					segC[ns] = c2;
					segP[ns] = b2;
					segL[ns++] = np;
				}
				denseRows(jac, r, ns, segC, segP, segL, jtj, jtr);
				continue;
			}
			for (int u = 0; u < nc; u++) {
				env[u] = pos[cols[u]];
				rowBase[u] = sparse.a.rowBase(env[u]);
			}
			// as denseRows: the 4 rows' products into each element in row order (the same bits as row by row)
			final double[] j0 = jac[0], j1 = jac[1], j2 = jac[2], j3 = jac[3];
			for (int u = 0; u < nc; u++) {
				final int cu = compact[u], eu = env[u], bu = rowBase[u];
				final double a0 = j0[cu], a1 = j1[cu], a2 = j2[cu], a3 = j3[cu];
				if (a0 != 0 && a1 != 0 && a2 != 0 && a3 != 0) {
					jtr[cols[u]] = jtr[cols[u]] + a0 * r[0] + a1 * r[1] + a2 * r[2] + a3 * r[3];
					for (int v = u; v < nc; v++) {
						final int ev = env[v], c = compact[v], at = eu >= ev ? bu + ev : rowBase[v] + eu;
						sv[at] = sv[at] + a0 * j0[c] + a1 * j1[c] + a2 * j2[c] + a3 * j3[c];
					}
					continue;
				}
				for (int k = 0; k < 4; k++) {
					final double[] row = jac[k];
					final double ja = row[cu];
					if (ja == 0) continue;
					jtr[cols[u]] += ja * r[k];
					for (int v = u; v < nc; v++) {
						final int ev = env[v];
						sv[eu >= ev ? bu + ev : rowBase[v] + eu] += ja * row[compact[v]];
					}
				}
			}
		}
		return cost;
	}

	/**
	 * A match's 4 Jacobian rows (compact columns; residuals r) into the dense upper triangle of jtj and into jtr:
	 * segment s is the compact columns [segC[s], segC[s] + segL[s]) at the problem's columns from segP[s],
	 * ascending. Each element gets the rows' products in row order, as four passes row by row would add them (the
	 * same bits), but is loaded and stored once; a zero entry of a row adds nothing, as there.
	 */
	private static void denseRows(final double[][] jac, final double[] r, final int ns, final int[] segC,
		final int[] segP, final int[] segL, final double[][] jtj, final double[] jtr)
	{
		final double[] j0 = jac[0], j1 = jac[1], j2 = jac[2], j3 = jac[3];
		for (int su = 0; su < ns; su++) {
			final int cu0 = segC[su], pu0 = segP[su], lu = segL[su];
			for (int uu = 0; uu < lu; uu++) {
				final int cu = cu0 + uu, pu = pu0 + uu;
				final double a0 = j0[cu], a1 = j1[cu], a2 = j2[cu], a3 = j3[cu];
				final double[] out = jtj[pu];
				if (a0 != 0 && a1 != 0 && a2 != 0 && a3 != 0) {
					jtr[pu] = jtr[pu] + a0 * r[0] + a1 * r[1] + a2 * r[2] + a3 * r[3];
					for (int sv = su; sv < ns; sv++) {
						final int cv0 = segC[sv] - segP[sv], from = sv == su ? pu : segP[sv], to = segP[sv] + segL[sv];
						for (int v = from; v < to; v++) {
							final int c = cv0 + v;
							out[v] = out[v] + a0 * j0[c] + a1 * j1[c] + a2 * j2[c] + a3 * j3[c];
						}
					}
					continue;
				}
				for (int k = 0; k < 4; k++) {
					final double[] row = jac[k];
					final double ja = row[cu];
					if (ja == 0) continue;
					jtr[pu] += ja * r[k];
					for (int sv = su; sv < ns; sv++) {
						final int cv0 = segC[sv] - segP[sv], from = sv == su ? pu : segP[sv], to = segP[sv] + segL[sv];
						for (int v = from; v < to; v++) out[v] += ja * row[cv0 + v];
					}
				}
			}
		}
	}
}
