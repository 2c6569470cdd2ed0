package org.overlaplens.model;

import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * Brown-Conrady radial (k1, k2) plus tangential (p1, p2) terms, used directly as the correction in
 * normalised coordinates X = (x - w/2) / R, Y = (y - h/2) / R (R = half the tile width):
 * X_u = X (1 + k1 r^2 + k2 r^4) + 2 p1 X Y + p2 (r^2 + 2 X^2), Y_u likewise with p1, p2 swapped.
 * The centre stays at the tile middle: the tangential terms absorb a decentred optical axis to first
 * order, and a free centre next to them would be an almost exact degeneracy for overlap-only data.
 */
public final class BrownConradyModel extends LensModel {

	private final double k1, k2, p1, p2;

	public BrownConradyModel(final int width, final int height, final double[] p) {
		super(width, height, p);
		if (p.length != 4) throw new IllegalArgumentException("expected 4 parameters k1, k2, p1, p2");
		k1 = p[0];
		k2 = p[1];
		p1 = p[2];
		p2 = p[3];
	}

	@Override
	public String type() {
		return LensFamily.BROWN.toString();
	}

	@Override
	public String[] parameterNames() {
		return new String[] { "k1", "k2", "p1", "p2" };
	}

	@Override
	public LensModel withParameters(final double[] parameters) {
		return new BrownConradyModel(width, height, parameters);
	}

	@Override
	public void apply(final double x, final double y, final double[] out) {
		final double X = nx(x), Y = ny(y), r2 = X * X + Y * Y;
		final double l = 1 + r2 * (k1 + k2 * r2);
		out[0] = mx + radius * (X * l + 2 * p1 * X * Y + p2 * (r2 + 2 * X * X));
		out[1] = my + radius * (Y * l + p1 * (r2 + 2 * Y * Y) + 2 * p2 * X * Y);
	}

	@Override
	public void parameterJacobian(final double x, final double y, final double[] jx, final double[] jy) {
		final double X = nx(x), Y = ny(y), r2 = X * X + Y * Y;
		jx[0] = radius * X * r2;
		jy[0] = radius * Y * r2;
		jx[1] = radius * X * r2 * r2;
		jy[1] = radius * Y * r2 * r2;
		jx[2] = radius * 2 * X * Y;
		jy[2] = radius * (r2 + 2 * Y * Y);
		jx[3] = radius * (r2 + 2 * X * X);
		jy[3] = radius * 2 * X * Y;
	}

	@Override
	public void pointJacobian(final double x, final double y, final double[] j) {
		final double X = nx(x), Y = ny(y), r2 = X * X + Y * Y;
		final double l = 1 + r2 * (k1 + k2 * r2), dl = 2 * (k1 + 2 * k2 * r2);
		j[0] = l + X * X * dl + 2 * p1 * Y + 6 * p2 * X;
		j[1] = X * Y * dl + 2 * p1 * X + 2 * p2 * Y;
		j[2] = X * Y * dl + 2 * p1 * X + 2 * p2 * Y;
		j[3] = l + Y * Y * dl + 6 * p1 * Y + 2 * p2 * X;
	}

	@Override
	public Map<String, Object> toJson() {
		final Map<String, Object> m = new LinkedHashMap<>();
		m.put("type", type());
		m.put("k1", k1);
		m.put("k2", k2);
		m.put("p1", p1);
		m.put("p2", p2);
		m.put("center", Arrays.asList(mx, my));
		m.put("radius", radius);
		m.put("tile_size", Arrays.asList(width, height));
		return m;
	}
}
