package org.overlaplens.model;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * A shared polynomial correction of degree d, as TrakEM2's lens correction uses, in normalised
 * coordinates X = (x - w/2) / R, Y = (y - h/2) / R: X_u = X + sum a_ij X^i Y^j, Y_u = Y + sum b_ij X^i Y^j
 * over 2 <= i + j <= d. The constant and linear terms are left out on purpose: an affine change of the
 * correction can be traded exactly against the tile placements (translation or affine alike), so
 * estimating them would leave the problem without a unique solution (the gauge is fixed here).
 */
public final class PolynomialModel extends LensModel {

	private final int degree;
	private final int[] ex, ey;

	public PolynomialModel(final int width, final int height, final int degree, final double[] p) {
		super(width, height, p);
		if (degree < 2) throw new IllegalArgumentException("polynomial degree must be at least 2");
		this.degree = degree;
		final int n = termCount(degree);
		if (p.length != 2 * n) throw new IllegalArgumentException("expected " + 2 * n + " parameters");
		ex = new int[n];
		ey = new int[n];
		int t = 0;
		for (int s = 2; s <= degree; s++) for (int j = 0; j <= s; j++) {
			ex[t] = s - j;
			ey[t] = j;
			t++;
		}
	}

	public static PolynomialModel identity(final int width, final int height, final int degree) {
		return new PolynomialModel(width, height, degree, new double[2 * termCount(degree)]);
	}

	/** Number of monomials of degree 2..d. */
	public static int termCount(final int degree) {
		int n = 0;
		for (int s = 2; s <= degree; s++) n += s + 1;
		return n;
	}

	public int degree() {
		return degree;
	}

	@Override
	public String type() {
		return LensFamily.POLYNOMIAL.toString();
	}

	@Override
	public String[] parameterNames() {
		final String[] s = new String[p.length];
		for (int t = 0; t < ex.length; t++) {
			s[t] = "a_" + ex[t] + "_" + ey[t];
			s[t + ex.length] = "b_" + ex[t] + "_" + ey[t];
		}
		return s;
	}

	@Override
	public LensModel withParameters(final double[] parameters) {
		return new PolynomialModel(width, height, degree, parameters);
	}

	@Override
	public void apply(final double x, final double y, final double[] out) {
		final double X = nx(x), Y = ny(y);
		final double[] px = powers(X), py = powers(Y);
		double sx = X, sy = Y;
		final int n = ex.length;
		for (int t = 0; t < n; t++) {
			final double m = px[ex[t]] * py[ey[t]];
			sx += p[t] * m;
			sy += p[t + n] * m;
		}
		out[0] = mx + radius * sx;
		out[1] = my + radius * sy;
	}

	@Override
	public void parameterJacobian(final double x, final double y, final double[] jx, final double[] jy) {
		final double[] px = powers(nx(x)), py = powers(ny(y));
		final int n = ex.length;
		for (int t = 0; t < n; t++) {
			final double m = radius * px[ex[t]] * py[ey[t]];
			jx[t] = m;
			jy[t] = 0;
			jx[t + n] = 0;
			jy[t + n] = m;
		}
	}

	@Override
	public void pointJacobian(final double x, final double y, final double[] j) {
		final double[] px = powers(nx(x)), py = powers(ny(y));
		double xx = 1, xy = 0, yx = 0, yy = 1;
		final int n = ex.length;
		for (int t = 0; t < n; t++) {
			final double dX = ex[t] == 0 ? 0 : ex[t] * px[ex[t] - 1] * py[ey[t]];
			final double dY = ey[t] == 0 ? 0 : ey[t] * px[ex[t]] * py[ey[t] - 1];
			xx += p[t] * dX;
			xy += p[t] * dY;
			yx += p[t + n] * dX;
			yy += p[t + n] * dY;
		}
		j[0] = xx;
		j[1] = xy;
		j[2] = yx;
		j[3] = yy;
	}

	private double[] powers(final double v) {
		final double[] q = new double[degree + 1];
		q[0] = 1;
		for (int i = 1; i <= degree; i++) q[i] = q[i - 1] * v;
		return q;
	}

	@Override
	public Map<String, Object> toJson() {
		final Map<String, Object> m = new LinkedHashMap<>();
		m.put("type", type());
		m.put("degree", degree);
		final List<Object> exps = new ArrayList<>();
		final List<Object> a = new ArrayList<>(), b = new ArrayList<>();
		for (int t = 0; t < ex.length; t++) {
			exps.add(Arrays.asList(ex[t], ey[t]));
			a.add(p[t]);
			b.add(p[t + ex.length]);
		}
		m.put("exponents", exps);
		m.put("coefficients_x", a);
		m.put("coefficients_y", b);
		m.put("center", Arrays.asList(mx, my));
		m.put("radius", radius);
		m.put("tile_size", Arrays.asList(width, height));
		return m;
	}
}
