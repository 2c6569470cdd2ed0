package org.overlaplens.model;

/**
 * The report's first-order radial model in division form, eq. (1)-(2):
 * x_u = c + (x_d - c) / (1 + K r^2), r = |x_d - c|, mapping distorted (raw) tile pixels to
 * undistorted ones. K is in px^-2 and the centre in pixels of the tile, as in the report.
 */
public final class DivisionModel implements PointMap {

	public final double k, xc, yc;

	public DivisionModel(final double k, final double xc, final double yc) {
		this.k = k;
		this.xc = xc;
		this.yc = yc;
	}

	@Override
	public void apply(final double x, final double y, final double[] out) {
		final double dx = x - xc, dy = y - yc;
		final double s = 1.0 / (1.0 + k * (dx * dx + dy * dy));
		out[0] = xc + dx * s;
		out[1] = yc + dy * s;
	}

	/** Radial map r_d -> r_u = r_d / (1 + K r_d^2). */
	public double undistortedRadius(final double rd) {
		return rd / (1.0 + k * rd * rd);
	}

	/**
	 * The radial map is monotone while K r^2 < 1 (K > 0), i.e. r < 1/sqrt(K); beyond it the model folds.
	 * For K < 0 it has a pole at K r^2 = -1. Returns the largest distorted radius where it is safe.
	 */
	public double monotoneRadius() {
		return k == 0 ? Double.POSITIVE_INFINITY : 1.0 / Math.sqrt(Math.abs(k));
	}

	/** True when the model is monotone (no fold, no pole) over the w x h tile. */
	public boolean isMonotoneOver(final double w, final double h) {
		double rMax = 0;
		for (final double cx : new double[] { 0, w }) for (final double cy : new double[] { 0, h })
			rMax = Math.max(rMax, Math.hypot(cx - xc, cy - yc));
		return rMax < monotoneRadius();
	}

	/**
	 * Inverse map (undistorted -> distorted): solve r_u = r / (1 + K r^2) for r on the monotone branch by
	 * Newton's method kept inside a bracket [0, r_max], so it never jumps to the other branch.
	 */
	public void inverse(final double xu, final double yu, final double[] out) {
		final double dx = xu - xc, dy = yu - yc;
		final double ru = Math.hypot(dx, dy);
		if (ru == 0 || k == 0) {
			out[0] = xu;
			out[1] = yu;
			return;
		}
		final double rd = distortedRadius(ru);
		out[0] = xc + dx * rd / ru;
		out[1] = yc + dy * rd / ru;
	}

	double distortedRadius(final double ru) {
		double lo = 0, hi = k > 0 ? monotoneRadius() : Math.max(ru * 4, 1);
		if (k < 0) {
			// r/(1+K r^2) grows without bound towards the pole; extend the bracket until it holds ru.
			final double pole = monotoneRadius();
			hi = Math.min(hi, pole);
			while (hi < pole && undistortedRadius(hi) < ru) hi = Math.min(pole, hi * 2);
		}
		else if (ru >= undistortedRadius(hi)) {
			throw new IllegalArgumentException("radius " + ru + " beyond the fold of the model");
		}
		double r = Math.min(Math.max(ru, lo), hi);
		for (int i = 0; i < 100; i++) {
			final double f = undistortedRadius(r) - ru;
			if (f > 0) hi = r;
			else lo = r;
			final double den = 1 + k * r * r;
			final double deriv = (1 - k * r * r) / (den * den);
			double next = r - f / deriv;
			if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
			if (Math.abs(next - r) < 1e-12 * Math.max(1, r)) return next;
			r = next;
		}
		return r;
	}
}
