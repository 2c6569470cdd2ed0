package org.overlaplens.model;

import java.util.LinkedHashMap;
import java.util.Map;

/**
 * The report's radial model in division form, eq. (1)-(2), with one ("division") or two ("division2")
 * radial terms: x_u = c + (x_d - c) / (1 + K1 r^2 + K2 r^4), r = |x_d - c|. Normalised parameters:
 * k1 = K1 R^2, k2 = K2 R^4 (R = half the tile width) and the centre as (xc - w/2) / (w/2),
 * (yc - h/2) / (h/2); so the report's regulariser (eq. 5) is simply cx^2 + cy^2 in these units.
 */
public final class RadialDivisionModel extends LensModel {

	private final int terms;
	private final double k1, k2, xc, yc;

	/** terms = 1 (division, parameters k1, cx, cy) or 2 (division2, k1, k2, cx, cy). */
	public RadialDivisionModel(final int width, final int height, final int terms, final double[] p) {
		super(width, height, p);
		if (terms != 1 && terms != 2) throw new IllegalArgumentException("1 or 2 radial terms");
		if (p.length != terms + 2) throw new IllegalArgumentException("expected " + (terms + 2) + " parameters");
		this.terms = terms;
		final double r2 = radius * radius;
		this.k1 = p[0] / r2;
		this.k2 = terms == 2 ? p[1] / (r2 * r2) : 0;
		this.xc = mx + p[terms] * 0.5 * width;
		this.yc = my + p[terms + 1] * 0.5 * height;
	}

	/**
	 * The one-term model with K and the centre exactly as given: apply computes with these very numbers (the
	 * synthetic montage's truth, a result.json read back by apply), where {@link #division} derives them from
	 * the normalised parameters and may differ in the last bit. The normalised parameters are those of
	 * {@link #division}.
	 */
	public static RadialDivisionModel exact(final int width, final int height, final double k, final double xc,
		final double yc)
	{
		return new RadialDivisionModel(width, height, division(width, height, k, xc, yc).p, k, xc, yc);
	}

	private RadialDivisionModel(final int width, final int height, final double[] p, final double k,
		final double xc, final double yc)
	{
		super(width, height, p);
		this.terms = 1;
		this.k1 = k;
		this.k2 = 0;
		this.xc = xc;
		this.yc = yc;
	}

	/** The model from the report's units (K in px^-2, centre in px). */
	public static RadialDivisionModel division(final int width, final int height, final double k, final double xc,
		final double yc)
	{
		final double r = 0.5 * width;
		return new RadialDivisionModel(width, height, 1, new double[] { k * r * r, (xc - 0.5 * width) / (0.5 * width),
			(yc - 0.5 * height) / (0.5 * height) });
	}

	public static RadialDivisionModel division2(final int width, final int height, final double k1, final double k2,
		final double xc, final double yc)
	{
		final double r = 0.5 * width;
		return new RadialDivisionModel(width, height, 2, new double[] { k1 * r * r, k2 * r * r * r * r,
			(xc - 0.5 * width) / (0.5 * width), (yc - 0.5 * height) / (0.5 * height) });
	}

	public int terms() {
		return terms;
	}

	public double k1() {
		return k1;
	}

	public double k2() {
		return k2;
	}

	public double xc() {
		return xc;
	}

	public double yc() {
		return yc;
	}

	@Override
	public String type() {
		return (terms == 1 ? LensFamily.DIVISION : LensFamily.DIVISION2).toString();
	}

	@Override
	public String[] parameterNames() {
		return terms == 1 ? new String[] { "k", "cx", "cy" } : new String[] { "k1", "k2", "cx", "cy" };
	}

	@Override
	public String[] reportNames() {
		return terms == 1 ? new String[] { "K", "xc", "yc" } : new String[] { "K1", "K2", "xc", "yc" };
	}

	@Override
	public double[] reportValues() {
		return terms == 1 ? new double[] { k1, xc, yc } : new double[] { k1, k2, xc, yc };
	}

	@Override
	public double[] reportScale() {
		final double r2 = radius * radius;
		return terms == 1 ? new double[] { 1 / r2, 0.5 * width, 0.5 * height } :
			new double[] { 1 / r2, 1 / (r2 * r2), 0.5 * width, 0.5 * height };
	}

	@Override
	public LensModel withParameters(final double[] parameters) {
		return new RadialDivisionModel(width, height, terms, parameters);
	}

	@Override
	public void apply(final double x, final double y, final double[] out) {
		final double dx = x - xc, dy = y - yc, r2 = dx * dx + dy * dy;
		final double s = 1.0 / (1.0 + r2 * (k1 + k2 * r2));
		out[0] = xc + dx * s;
		out[1] = yc + dy * s;
	}

	@Override
	public void parameterJacobian(final double x, final double y, final double[] jx, final double[] jy) {
		final double dx = x - xc, dy = y - yc, r2 = dx * dx + dy * dy;
		final double s = 1.0 / (1.0 + r2 * (k1 + k2 * r2)), s2 = s * s;
		final double rr = radius * radius;
		// d s / d K1 = -s^2 r^2, d s / d K2 = -s^2 r^4
		jx[0] = -dx * r2 * s2 / rr;
		jy[0] = -dy * r2 * s2 / rr;
		if (terms == 2) {
			jx[1] = -dx * r2 * r2 * s2 / (rr * rr);
			jy[1] = -dy * r2 * r2 * s2 / (rr * rr);
		}
		// d s / d xc = -s^2 D'(r2) d r2 / d xc = 2 dx s^2 D', D' = K1 + 2 K2 r2
		final double dp = k1 + 2 * k2 * r2;
		final double hw = 0.5 * width, hh = 0.5 * height;
		jx[terms] = (1 - s + 2 * dx * dx * s2 * dp) * hw;
		jy[terms] = (2 * dx * dy * s2 * dp) * hw;
		jx[terms + 1] = (2 * dx * dy * s2 * dp) * hh;
		jy[terms + 1] = (1 - s + 2 * dy * dy * s2 * dp) * hh;
	}

	@Override
	public void pointJacobian(final double x, final double y, final double[] j) {
		final double dx = x - xc, dy = y - yc, r2 = dx * dx + dy * dy;
		final double s = 1.0 / (1.0 + r2 * (k1 + k2 * r2)), s2 = s * s;
		final double g = 2 * s2 * (k1 + 2 * k2 * r2);
		j[0] = s - g * dx * dx;
		j[1] = -g * dx * dy;
		j[2] = -g * dx * dy;
		j[3] = s - g * dy * dy;
	}

	/**
	 * True when the model has no fold and no pole over the w x h rectangle from (0, 0): for one term, when
	 * |K| r^2 < 1 out to the farthest corner (K > 0 folds at K r^2 = 1, K < 0 has its pole at K r^2 = -1).
	 */
	public boolean isMonotoneOver(final double w, final double h) {
		double rMax = 0;
		for (final double cx : new double[] { 0, w }) for (final double cy : new double[] { 0, h })
			rMax = Math.max(rMax, Math.hypot(cx - xc, cy - yc));
		final double limit = terms == 2 ? monotoneLimit() : k1 == 0 ? Double.POSITIVE_INFINITY : 1.0 / Math.sqrt(
			Math.abs(k1));
		return rMax < limit;
	}

	/** Largest distorted radius up to which r -> r / D(r^2) is increasing with D > 0 (cached). */
	private volatile double limit = -1;

	private boolean monotoneAt(final double r) {
		final double r2 = r * r, d = 1 + r2 * (k1 + k2 * r2);
		return d > 0 && d - 2 * r2 * (k1 + 2 * k2 * r2) > 0;
	}

	private double monotoneLimit() {
		if (limit >= 0) return limit;
		final double far = 8 * Math.hypot(width, height);
		double lo = 0, hi = -1;
		for (int i = 1; i <= 512; i++) {
			final double r = far * i / 512;
			if (!monotoneAt(r)) {
				hi = r;
				break;
			}
			lo = r;
		}
		if (hi < 0) return limit = far;
		for (int i = 0; i < 60; i++) {
			final double mid = 0.5 * (lo + hi);
			if (monotoneAt(mid)) lo = mid;
			else hi = mid;
		}
		return limit = lo;
	}

	private double undistorted(final double r) {
		final double r2 = r * r;
		return r / (1 + r2 * (k1 + k2 * r2));
	}

	/**
	 * Radial inverse: solve r_u = r / D(r^2) for the distorted radius on the monotone branch [0, limit] by
	 * Newton's method safeguarded by bisection inside that bracket (so it cannot cross a fold or pole).
	 */
	@Override
	public void inverse(final double xu, final double yu, final double x0, final double y0, final double[] out) {
		final double dx = xu - xc, dy = yu - yc, ru = Math.hypot(dx, dy);
		if (ru == 0) {
			out[0] = xu;
			out[1] = yu;
			return;
		}
		double lo = 0, hi = monotoneLimit();
		if (ru > undistorted(hi)) {
			out[0] = Double.NaN;
			out[1] = Double.NaN;
			return;
		}
		// start from the given raw point's radius (the observed point: within a pixel of the answer)
		final double r0 = Math.hypot(x0 - xc, y0 - yc);
		double r = Math.min(Double.isFinite(r0) ? r0 : ru, hi);
		for (int i = 0; i < 200; i++) {
			final double f = undistorted(r) - ru;
			if (Math.abs(f) <= 1e-13 * Math.max(1, ru) || hi - lo <= 1e-14 * Math.max(1, r)) break;
			if (f > 0) hi = r;
			else lo = r;
			final double r2 = r * r, d = 1 + r2 * (k1 + k2 * r2);
			final double deriv = (d - 2 * r2 * (k1 + 2 * k2 * r2)) / (d * d);
			double next = r - f / deriv;
			// Newton only where it stays inside the bracket and shrinks it usefully, else bisect
			if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
			r = next;
		}
		out[0] = xc + dx * r / ru;
		out[1] = yc + dy * r / ru;
	}

	/**
	 * The radial map r -> r / D(r^2) must be increasing (and D > 0) up to the farthest tile corner; for
	 * division that is K r^2 < 1 when K > 0 and 1 + K r^2 > 0 when K < 0. Checked on a fine radial sampling.
	 */
	@Override
	public String foldProblem() {
		double rMax = 0;
		for (final double cx : new double[] { 0, width }) for (final double cy : new double[] { 0, height })
			rMax = Math.max(rMax, Math.hypot(cx - xc, cy - yc));
		for (int i = 0; i <= 4096; i++) {
			final double r = rMax * i / 4096, r2 = r * r;
			final double d = 1 + r2 * (k1 + k2 * r2);
			final double slope = d - 2 * r2 * (k1 + 2 * k2 * r2); // numerator of d(r/D)/dr
			if (!(d > 0) || !(slope > 0)) return type() + " model folds inside the tile: K r^2 terms reach " +
				String.format("%.3g", r2 * (k1 + k2 * r2)) + " at radius " + String.format("%.1f", r) +
				" px from the centre (corner radius " + String.format("%.1f", rMax) + " px)";
		}
		return super.foldProblem();
	}

	@Override
	public Map<String, Object> toJson() {
		final Map<String, Object> m = new LinkedHashMap<>();
		m.put("type", type());
		if (terms == 1) m.put("K", k1);
		else {
			m.put("K1", k1);
			m.put("K2", k2);
		}
		m.put("center", java.util.Arrays.asList(xc, yc));
		m.put("tile_size", java.util.Arrays.asList(width, height));
		return m;
	}
}
