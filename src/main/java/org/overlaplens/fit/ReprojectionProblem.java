package org.overlaplens.fit;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;

import org.overlaplens.model.LensModel;
import org.overlaplens.model.TilePlacement;

/**
 * The default objective: residuals in raw pixels. For a match (a in tile A, b in tile B) the point b is
 * corrected, placed in the montage by B's placement, taken back into A's corrected frame by A's inverse
 * placement and through the inverse correction into A's raw pixels, and compared with the observed a;
 * and the same from A to B. Measuring in raw pixels is what makes the model unable to win by shrinking
 * everything (the collapse of the report's D, see method.md): a scale of the correction cancels.
 * Each direction enters with weight 1/sqrt(2), so the sum of squares counts each match once, as the
 * pairwise ML residual would (noise in both points), and J^T J is the Fisher information times 2 sigma^2.
 * <p>
 * Parameter vector: the model's normalised parameters, then the placement parameters of every tile
 * but the fixed ones (one, or one per separately matched montage such as a layer), in tile order.
 */
public final class ReprojectionProblem {

	final LensModel template;
	final TilePlacement placement;
	/** The first fixed tile (the one that names the fit's gauge). */
	final int tiles, fixed;
	/** Placement parameters of each fixed tile (null for the others); where each tile's start in theta is. */
	final double[][] fixedQ;
	private final int[] base;
	private final int estimated;
	final int n;
	final int[] ta, tb;
	final double[] xa, ya, xb, yb;
	/** Per-match weight (robust weight; 0 = excluded). */
	final double[] weight;

	private static final double HALF = Math.sqrt(0.5);
	/** Residual given to a point whose inverse does not exist (folded model): large but finite. */
	static final double INVALID = 1e6;

	ReprojectionProblem(final LensModel template, final TilePlacement placement, final int tiles, final int fixed,
		final double[] fixedQ, final int[] ta, final double[] xa, final double[] ya, final int[] tb, final double[] xb,
		final double[] yb)
	{
		this(template, placement, tiles, only(tiles, fixed, fixedQ), ta, xa, ya, tb, xb, yb);
	}

	/** Several fixed tiles: {@code fixedQ[t]} non-null for each (the first of them names the gauge). */
	ReprojectionProblem(final LensModel template, final TilePlacement placement, final int tiles,
		final double[][] fixedQ, final int[] ta, final double[] xa, final double[] ya, final int[] tb, final double[] xb,
		final double[] yb)
	{
		this.template = template;
		this.placement = placement;
		this.tiles = tiles;
		this.fixedQ = new double[tiles][];
		base = new int[tiles];
		int first = -1, k = 0;
		for (int t = 0; t < tiles; t++) {
			if (fixedQ[t] != null) {
				this.fixedQ[t] = fixedQ[t].clone();
				base[t] = -1;
				if (first < 0) first = t;
			}
			else base[t] = template.parameterCount() + (k++) * placement.count;
		}
		if (first < 0) throw new IllegalArgumentException("no fixed tile");
		this.fixed = first;
		this.estimated = k;
		this.n = ta.length;
		this.ta = ta;
		this.tb = tb;
		this.xa = xa;
		this.ya = ya;
		this.xb = xb;
		this.yb = yb;
		this.weight = new double[n];
		java.util.Arrays.fill(weight, 1);
	}

	private static double[][] only(final int tiles, final int fixed, final double[] q) {
		final double[][] all = new double[tiles][];
		all[fixed] = q;
		return all;
	}

	int modelCount() {
		return template.parameterCount();
	}

	int parameterCount() {
		return template.parameterCount() + estimated * placement.count;
	}

	/** Start of tile t's placement parameters in the vector, or -1 for the fixed tile. */
	int base(final int t) {
		return base[t];
	}

	/** Placement parameters of every tile (the fixed one included) from a parameter vector. */
	double[][] placements(final double[] theta) {
		final double[][] q = new double[tiles][];
		for (int t = 0; t < tiles; t++) {
			final int b = base(t);
			q[t] = b < 0 ? fixedQ[t].clone() : java.util.Arrays.copyOfRange(theta, b, b + placement.count);
		}
		return q;
	}

	double[] pack(final LensModel model, final double[][] q) {
		final double[] theta = new double[parameterCount()];
		System.arraycopy(model.parameters(), 0, theta, 0, model.parameterCount());
		for (int t = 0; t < tiles; t++) {
			final int b = base(t);
			if (b >= 0) System.arraycopy(q[t], 0, theta, b, placement.count);
		}
		return theta;
	}

	/**
	 * Residuals (4 per match: A->B x, y, B->A x, y, weighted) into r and, when jac is not null, the
	 * Jacobian rows. Returns the unweighted per-match residual magnitude sqrt((|r_ab|^2 + |r_ba|^2) / 2)
	 * into rho when not null.
	 */
	void evaluate(final double[] theta, final double[] r, final double[][] jac, final double[] rho) {
		final int nm = template.parameterCount();
		final LensModel model = template.withParameters(java.util.Arrays.copyOf(theta, nm));
		final double[][] q = placements(theta);
		final Work w = new Work(nm, placement.count);
		for (int i = 0; i < n; i++) {
			final double s = Math.sqrt(weight[i]) * HALF;
			final int row = 4 * i;
			final double e1 = direction(model, q, tb[i], xb[i], yb[i], ta[i], xa[i], ya[i], theta.length, w,
				r, row, jac, s);
			final double e2 = direction(model, q, ta[i], xa[i], ya[i], tb[i], xb[i], yb[i], theta.length, w,
				r, row + 2, jac, s);
			if (rho != null) rho[i] = Math.sqrt(0.5 * (e1 + e2));
		}
	}

	/**
	 * The weighted sum of squared residuals at theta and, when jtj is not null, the normal equations J^T J
	 * (upper triangle and diagonal; the lower triangle is left alone) and J^T r, accumulated match by match
	 * without storing J (the Jacobian of 10^5 matches would be 4 x 10^5 rows). Each row is non-zero only in
	 * the model's columns and the two tiles' placement columns, so only those are summed. Matches with
	 * weight 0 are skipped (they add exact zeros). The summation order is fixed: the same bits every time.
	 */
	double normalEquations(final double[] theta, final double[][] jtj, final double[] jtr) {
		final int nm = template.parameterCount(), p = theta.length;
		final LensModel model = template.withParameters(java.util.Arrays.copyOf(theta, nm));
		final double[][] q = placements(theta);
		// Fixed chunks (by n and p only, not by the thread count), summed in chunk order: the same bits for
		// any number of threads. Large p (many tiles) stays in one chunk: a p x p partial per chunk.
		final int chunks = p > 64 ? 1 : (int) Math.max(1, Math.min(8, n / CHUNK));
		if (chunks == 1) return accumulate(model, q, 0, n, p, jtj, jtr);
		final double[] cost = new double[chunks];
		final double[][][] pj = jtj == null ? null : new double[chunks][p][p];
		final double[][] pg = jtj == null ? null : new double[chunks][p];
		// the caller and the helpers take chunks from one counter until none is left: no thread waits while
		// work remains (each chunk still writes only its own partial sums)
		final java.util.concurrent.atomic.AtomicInteger next = new java.util.concurrent.atomic.AtomicInteger();
		final Runnable worker = () -> {
			for (int k; (k = next.getAndIncrement()) < chunks;) {
				final int from = (int) ((long) n * k / chunks), to = (int) ((long) n * (k + 1) / chunks);
				cost[k] = accumulate(model, q, from, to, p, pj == null ? null : pj[k], pg == null ? null : pg[k]);
			}
		};
		final List<Future<?>> pending = new ArrayList<>();
		if (pool != null) for (int h = 0; h < helpers; h++) pending.add(pool.submit(worker));
		worker.run();
		for (final Future<?> f : pending) join(f);
		double sum = 0;
		for (int c = 0; c < chunks; c++) sum += cost[c];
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
		return sum;
	}

	/** Matches per chunk of the parallel passes (at least; at most 8 chunks). */
	static final int CHUNK = 8192;

	private ExecutorService pool;

	private int helpers;

	/** Runs this problem's passes over the matches on threads - 1 helper threads (closing stops them). */
	Threads threads(final int threads) {
		final Threads t = new Threads(threads);
		pool = t.pool;
		helpers = Math.max(0, threads - 1);
		return t;
	}

	/** The helper threads of {@link #threads(int)}. */
	final class Threads implements AutoCloseable {
		final ExecutorService pool;

		Threads(final int threads) {
			pool = threads > 1 ? Executors.newFixedThreadPool(threads - 1, r -> {
				final Thread t = new Thread(r, "reprojection");
				t.setDaemon(true);
				return t;
			}) : null;
		}

		@Override
		public void close() {
			if (pool != null) pool.shutdownNow();
			ReprojectionProblem.this.pool = null;
		}
	}

	private static void join(final Future<?> f) {
		try {
			f.get();
		}
		catch (final InterruptedException e) {
			Thread.currentThread().interrupt();
			throw new IllegalStateException("interrupted", e);
		}
		catch (final ExecutionException e) {
			final Throwable c = e.getCause();
			if (c instanceof RuntimeException) throw (RuntimeException) c;
			if (c instanceof Error) throw (Error) c;
			throw new IllegalStateException(c);
		}
	}

	/** Cost and (when jtj is not null: zeroed first) normal equations of matches [from, to). */
	private double accumulate(final LensModel model, final double[][] q, final int from, final int to, final int p,
		final double[][] jtj, final double[] jtr)
	{
		final int nm = template.parameterCount(), np = placement.count;
		final Work w = new Work(nm, np);
		final double[] r = new double[4];
		final double[][] jac = jtj == null ? null : new double[4][p];
		final int[] cols = new int[nm + 2 * np];
		if (jtj != null) {
			for (final double[] row : jtj) java.util.Arrays.fill(row, 0);
			java.util.Arrays.fill(jtr, 0);
		}
		double cost = 0;
		for (int i = from; i < to; i++) {
			if (weight[i] == 0) continue;
			final double s = Math.sqrt(weight[i]) * HALF;
			direction(model, q, tb[i], xb[i], yb[i], ta[i], xa[i], ya[i], p, w, r, 0, jac, s);
			direction(model, q, ta[i], xa[i], ya[i], tb[i], xb[i], yb[i], p, w, r, 2, jac, s);
			cost += r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3];
			if (jtj == null) continue;
			// the row's non-zero columns, ascending: the model's, then the two tiles' blocks by position
			int nc = 0;
			for (int j = 0; j < nm; j++) cols[nc++] = j;
			final int b1 = Math.min(base(ta[i]), base(tb[i])), b2 = Math.max(base(ta[i]), base(tb[i]));
			if (b1 >= 0) for (int j = 0; j < np; j++) cols[nc++] = b1 + j;
			if (b2 >= 0 && b2 != b1) for (int j = 0; j < np; j++) cols[nc++] = b2 + j;
			for (int k = 0; k < 4; k++) {
				final double[] row = jac[k];
				final double rk = r[k];
				for (int u = 0; u < nc; u++) {
					final int a = cols[u];
					final double ja = row[a];
					if (ja == 0) continue;
					jtr[a] += ja * rk;
					final double[] out = jtj[a];
					for (int v = u; v < nc; v++) out[cols[v]] += ja * row[cols[v]];
				}
			}
		}
		return cost;
	}

	private static final class Work {
		final double[] c = new double[2], y = new double[2], qd = new double[2], a = new double[4],
			ad = new double[4], adInv = new double[4], jq = new double[4];
		final double[] jsx, jsy, jqx, jqy;
		final double[][] da;

		Work(final int nm, final int np) {
			jsx = new double[nm];
			jsy = new double[nm];
			jqx = new double[nm];
			jqy = new double[nm];
			da = new double[Math.max(0, np - 2)][4];
		}
	}

	/**
	 * One direction: the point (xs, ys) of tile s mapped into tile d's raw pixels, minus (xd, yd).
	 * Returns the squared unweighted residual. Derivatives by implicit differentiation of C(q) = y:
	 * dq = J_C(q)^-1 (dy - dC/dtheta(q) dtheta).
	 */
	private double direction(final LensModel model, final double[][] q, final int s, final double xs,
		final double ys, final int d, final double xd, final double yd, final int pc, final Work w, final double[] r,
		final int row, final double[][] jac, final double weight)
	{
		final double mx = 0.5 * template.width, my = 0.5 * template.height, rad = 0.5 * template.width;
		model.apply(xs, ys, w.c);
		final double[] as = new double[4];
		placement.linear(q[s], 0, rad, as);
		placement.linear(q[d], 0, rad, w.ad);
		final double cx = w.c[0] - mx, cy = w.c[1] - my;
		final double gx = as[0] * cx + as[1] * cy + mx + q[s][0], gy = as[2] * cx + as[3] * cy + my + q[s][1];
		final double detA = w.ad[0] * w.ad[3] - w.ad[1] * w.ad[2];
		w.adInv[0] = w.ad[3] / detA;
		w.adInv[1] = -w.ad[1] / detA;
		w.adInv[2] = -w.ad[2] / detA;
		w.adInv[3] = w.ad[0] / detA;
		final double zx = gx - mx - q[d][0], zy = gy - my - q[d][1];
		final double yx = w.adInv[0] * zx + w.adInv[1] * zy + mx, yy = w.adInv[2] * zx + w.adInv[3] * zy + my;
		model.inverse(yx, yy, xd, yd, w.qd);
		if (!Double.isFinite(w.qd[0])) {
			r[row] = INVALID * weight;
			r[row + 1] = INVALID * weight;
			if (jac != null) {
				java.util.Arrays.fill(jac[row], 0);
				java.util.Arrays.fill(jac[row + 1], 0);
			}
			return 2 * INVALID * INVALID;
		}
		final double ex = w.qd[0] - xd, ey = w.qd[1] - yd;
		r[row] = ex * weight;
		r[row + 1] = ey * weight;
		if (jac == null) return ex * ex + ey * ey;
		final double[] jx = jac[row], jy = jac[row + 1];
		java.util.Arrays.fill(jx, 0);
		java.util.Arrays.fill(jy, 0);
		model.pointJacobian(w.qd[0], w.qd[1], w.jq);
		final double dj = w.jq[0] * w.jq[3] - w.jq[1] * w.jq[2];
		// K = J_C(q)^-1
		final double k0 = w.jq[3] / dj, k1 = -w.jq[1] / dj, k2 = -w.jq[2] / dj, k3 = w.jq[0] / dj;
		// M = K A_d^-1: maps a change of the montage point g into a change of q
		final double m0 = k0 * w.adInv[0] + k1 * w.adInv[2], m1 = k0 * w.adInv[1] + k1 * w.adInv[3];
		final double m2 = k2 * w.adInv[0] + k3 * w.adInv[2], m3 = k2 * w.adInv[1] + k3 * w.adInv[3];
		// model parameters: dy = A_d^-1 A_s dC(p_s), minus dC(q)
		final int nm = model.parameterCount();
		model.parameterJacobian(xs, ys, w.jsx, w.jsy);
		model.parameterJacobian(w.qd[0], w.qd[1], w.jqx, w.jqy);
		for (int j = 0; j < nm; j++) {
			final double gxj = as[0] * w.jsx[j] + as[1] * w.jsy[j], gyj = as[2] * w.jsx[j] + as[3] * w.jsy[j];
			final double dqx = m0 * gxj + m1 * gyj - (k0 * w.jqx[j] + k1 * w.jqy[j]);
			final double dqy = m2 * gxj + m3 * gyj - (k2 * w.jqx[j] + k3 * w.jqy[j]);
			jx[j] = dqx * weight;
			jy[j] = dqy * weight;
		}
		final int np = placement.count;
		// source placement: dg = dt + dA (c - m)
		final int bs = base(s);
		if (bs >= 0) {
			jx[bs] = m0 * weight;
			jy[bs] = m2 * weight;
			jx[bs + 1] = m1 * weight;
			jy[bs + 1] = m3 * weight;
			if (np > 2) {
				placement.linearDerivative(q[s], 0, rad, w.da);
				for (int k = 0; k < np - 2; k++) {
					final double[] a = w.da[k];
					final double gxk = a[0] * cx + a[1] * cy, gyk = a[2] * cx + a[3] * cy;
					jx[bs + 2 + k] = (m0 * gxk + m1 * gyk) * weight;
					jy[bs + 2 + k] = (m2 * gxk + m3 * gyk) * weight;
				}
			}
		}
		// destination placement: P_d(y) = g, so dy = -A_d^-1 dP_d(y): dq = -M dP_d(y)
		final int bd = base(d);
		if (bd >= 0) {
			jx[bd] = -m0 * weight;
			jy[bd] = -m2 * weight;
			jx[bd + 1] = -m1 * weight;
			jy[bd + 1] = -m3 * weight;
			if (np > 2) {
				placement.linearDerivative(q[d], 0, rad, w.da);
				final double vx = yx - mx, vy = yy - my;
				for (int k = 0; k < np - 2; k++) {
					final double[] a = w.da[k];
					final double gxk = a[0] * vx + a[1] * vy, gyk = a[2] * vx + a[3] * vy;
					jx[bd + 2 + k] = -(m0 * gxk + m1 * gyk) * weight;
					jy[bd + 2 + k] = -(m2 * gxk + m3 * gyk) * weight;
				}
			}
		}
		return ex * ex + ey * ey;
	}
}
