package org.overlaplens.fit;

import org.overlaplens.model.LensModel;
import org.overlaplens.model.TilePlacement;

/**
 * The default objective: residuals in raw pixels. For a match (a in tile A, b in tile B) the point b is
 * corrected, placed in the montage by B's placement, taken back into A's corrected frame by A's inverse
 * placement and through the inverse correction into A's raw pixels, and compared with the observed a;
 * and the same from A to B. Measuring in raw pixels is what makes the model unable to win by shrinking
 * everything (the collapse of the report's D, see docs/method.md): a scale of the correction cancels.
 * Each direction enters with weight 1/sqrt(2), so the sum of squares counts each match once, as the
 * pairwise ML residual would (noise in both points), and J^T J is the Fisher information times 2 sigma^2.
 * <p>
 * Parameter vector: the model's normalised parameters, then the placement parameters of every tile
 * but the fixed ones (one, or one per separately matched montage such as a layer), in tile order.
 * <p>
 * This class is the residual and its Jacobian, match by match; {@link NormalEquations} sums them into
 * J^T J and J^T r for given weights. The problem itself holds no weights and is not changed by a fit.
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
	/**
	 * A quadratic penalty lambda B on the model's parameters (model block, nm x nm), or null: the smooth
	 * field's bending energy ({@link SmoothField}). {@link NormalEquations} adds theta_m^T (lambda B) theta_m to
	 * the cost; the residuals ({@link #evaluate}) stay the matches' own.
	 */
	final double[][] penalty;
	/** What the penalty is and how its weight was chosen (result.json), or null. */
	final BendingPenalty bending;
	/** Above this many estimated placement parameters the normal equations are sparse ({@link NormalMatrix}). */
	private final int denseLimit;
	/** The sparse layout, made on first use (one per problem: the tile graph's ordering). */
	private TileGraphNormal.Layout layout;

	private static final double HALF = Math.sqrt(0.5);
	/** Residual given to a point whose inverse does not exist (folded model): large but finite. */
	static final double INVALID = 1e6;

	/**
	 * The matches' problem for a model family (template) and tile model: the anchors of the matches (the fixed
	 * tile and any further ones) keep their initial placements, every other tile's are unknowns.
	 */
	ReprojectionProblem(final IndexedMatches m, final LensModel template, final TilePlacement placement) {
		this.template = template;
		this.placement = placement;
		this.tiles = m.ids.size();
		this.fixedQ = new double[tiles][];
		base = new int[tiles];
		int first = -1, k = 0;
		for (int t = 0; t < tiles; t++) {
			if (m.anchor[t]) {
				fixedQ[t] = placement.fromOffset(m.offsets[t][0], m.offsets[t][1]);
				base[t] = -1;
				if (first < 0) first = t;
			}
			else base[t] = template.parameterCount() + (k++) * placement.count;
		}
		if (first < 0) throw new IllegalArgumentException("no fixed tile");
		this.fixed = first;
		this.estimated = k;
		this.n = m.ta.length;
		this.ta = m.ta;
		this.tb = m.tb;
		this.xa = m.xa;
		this.ya = m.ya;
		this.xb = m.xb;
		this.yb = m.yb;
		this.penalty = null;
		this.bending = null;
		this.denseLimit = NormalEquations.DENSE_LIMIT;
	}

	/** The same problem with a penalty lambda B on the model's parameters (null: none). */
	private ReprojectionProblem(final ReprojectionProblem o, final double[][] penalty, final BendingPenalty bending,
		final int denseLimit)
	{
		template = o.template;
		placement = o.placement;
		tiles = o.tiles;
		fixed = o.fixed;
		fixedQ = o.fixedQ;
		base = o.base;
		estimated = o.estimated;
		n = o.n;
		ta = o.ta;
		tb = o.tb;
		xa = o.xa;
		ya = o.ya;
		xb = o.xb;
		yb = o.yb;
		this.penalty = penalty;
		this.bending = bending;
		this.denseLimit = denseLimit;
	}

	/**
	 * The same problem solved in the sparse layout above limit estimated placement parameters (tests compare the
	 * layouts on one small montage with 0 and {@link Integer#MAX_VALUE}).
	 */
	ReprojectionProblem withDenseLimit(final int limit) {
		return new ReprojectionProblem(this, penalty, bending, limit);
	}

	/** Whether its normal equations take the tile graph's sparse layout ({@link TileGraphNormal}). */
	boolean sparse() {
		return estimated * placement.count > denseLimit;
	}

	/** The sparse layout (the tile graph's ordering), made once. */
	synchronized TileGraphNormal.Layout layout() {
		if (layout == null) layout = new TileGraphNormal.Layout(this);
		return layout;
	}

	/** This problem (unpenalised) with the penalty lambda B (modelCount() square) on the model's parameters. */
	ReprojectionProblem penalised(final double[][] lambdaB, final BendingPenalty bending) {
		if (lambdaB.length != modelCount()) throw new IllegalArgumentException(lambdaB.length + " x " + lambdaB.length +
			" penalty for " + modelCount() + " model parameters");
		return new ReprojectionProblem(this, lambdaB, bending, denseLimit);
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

	/** A model of the template's family with theta's model part. */
	LensModel model(final double[] theta) {
		return template.withParameters(java.util.Arrays.copyOf(theta, template.parameterCount()));
	}

	/** All ones: every match counted fully. */
	double[] unitWeights() {
		final double[] w = new double[n];
		java.util.Arrays.fill(w, 1);
		return w;
	}

	/**
	 * Residuals (4 per match: A->B x, y, B->A x, y, each scaled by sqrt(weight[i] / 2)) into r and, when jac is
	 * not null, the Jacobian rows. Returns the unweighted per-match residual magnitude
	 * sqrt((|r_ab|^2 + |r_ba|^2) / 2) into rho when not null.
	 */
	void evaluate(final double[] theta, final double[] weight, final double[] r, final double[][] jac,
		final double[] rho)
	{
		final LensModel model = model(theta);
		final double[][] q = placements(theta);
		final Scratch w = scratch();
		for (int i = 0; i < n; i++) {
			final double e = rows(model, q, i, weight[i], w, r, 4 * i, jac, base(ta[i]), base(tb[i]));
			if (rho != null) rho[i] = Math.sqrt(0.5 * e);
		}
	}

	/**
	 * The 4 residual rows of match i, scaled by sqrt(weight / 2), into r[row..row+3] and (when jac is not null)
	 * jac[row..row+3]: the model's columns first, tile A's placement columns from colA and tile B's from colB (-1:
	 * that tile is fixed). With colA = base(A), colB = base(B) the rows are the whole Jacobian's; NormalEquations
	 * gives compact rows (model, A, B: nm + 2 np columns), so that a pass does not cost O(parameters) per match.
	 * Returns the unweighted |r_ab|^2 + |r_ba|^2.
	 */
	double rows(final LensModel model, final double[][] q, final int i, final double weight, final Scratch w,
		final double[] r, final int row, final double[][] jac, final int colA, final int colB)
	{
		final double s = Math.sqrt(weight) * HALF;
		final double e1 = direction(model, q, tb[i], xb[i], yb[i], ta[i], xa[i], ya[i], colB, colA, w, r, row, jac, s);
		final double e2 = direction(model, q, ta[i], xa[i], ya[i], tb[i], xb[i], yb[i], colA, colB, w, r, row + 2, jac,
			s);
		return e1 + e2;
	}

	/** Scratch for one thread's passes over the matches. */
	Scratch scratch() {
		return new Scratch(template.parameterCount(), placement.count);
	}

	/** Per-thread temporaries of {@link #direction}, allocated once per pass. */
	static final class Scratch {
		final double[] c = new double[2], y = new double[2], qd = new double[2], a = new double[4],
			ad = new double[4], adInv = new double[4], jq = new double[4];
		final double[] jsx, jsy, jqx, jqy;
		final double[][] da;

		Scratch(final int nm, final int np) {
			jsx = new double[nm];
			jsy = new double[nm];
			jqx = new double[nm];
			jqy = new double[nm];
			da = new double[Math.max(0, np - 2)][4];
		}
	}

	/**
	 * One direction: the point (xs, ys) of tile s mapped into tile d's raw pixels, minus (xd, yd), into r (and
	 * jac) times scale. Returns the squared unscaled residual. Derivatives by implicit differentiation of C(q) = y:
	 * dq = J_C(q)^-1 (dy - dC/dtheta(q) dtheta).
	 */
	private double direction(final LensModel model, final double[][] q, final int s, final double xs,
		final double ys, final int d, final double xd, final double yd, final int bs, final int bd, final Scratch w,
		final double[] r, final int row, final double[][] jac, final double scale)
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
			r[row] = INVALID * scale;
			r[row + 1] = INVALID * scale;
			if (jac != null) {
				java.util.Arrays.fill(jac[row], 0);
				java.util.Arrays.fill(jac[row + 1], 0);
			}
			return 2 * INVALID * INVALID;
		}
		final double ex = w.qd[0] - xd, ey = w.qd[1] - yd;
		r[row] = ex * scale;
		r[row + 1] = ey * scale;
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
			jx[j] = dqx * scale;
			jy[j] = dqy * scale;
		}
		final int np = placement.count;
		// source placement: dg = dt + dA (c - m)
		if (bs >= 0) {
			jx[bs] = m0 * scale;
			jy[bs] = m2 * scale;
			jx[bs + 1] = m1 * scale;
			jy[bs + 1] = m3 * scale;
			if (np > 2) {
				placement.linearDerivative(q[s], 0, rad, w.da);
				for (int k = 0; k < np - 2; k++) {
					final double[] a = w.da[k];
					final double gxk = a[0] * cx + a[1] * cy, gyk = a[2] * cx + a[3] * cy;
					jx[bs + 2 + k] = (m0 * gxk + m1 * gyk) * scale;
					jy[bs + 2 + k] = (m2 * gxk + m3 * gyk) * scale;
				}
			}
		}
		// destination placement: P_d(y) = g, so dy = -A_d^-1 dP_d(y): dq = -M dP_d(y)
		if (bd >= 0) {
			jx[bd] = -m0 * scale;
			jy[bd] = -m2 * scale;
			jx[bd + 1] = -m1 * scale;
			jy[bd + 1] = -m3 * scale;
			if (np > 2) {
				placement.linearDerivative(q[d], 0, rad, w.da);
				final double vx = yx - mx, vy = yy - my;
				for (int k = 0; k < np - 2; k++) {
					final double[] a = w.da[k];
					final double gxk = a[0] * vx + a[1] * vy, gyk = a[2] * vx + a[3] * vy;
					jx[bd + 2 + k] = -(m0 * gxk + m1 * gyk) * scale;
					jy[bd + 2 + k] = -(m2 * gxk + m3 * gyk) * scale;
				}
			}
		}
		return ex * ex + ey * ey;
	}
}
