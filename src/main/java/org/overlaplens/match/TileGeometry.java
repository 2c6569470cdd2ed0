package org.overlaplens.match;

import java.util.Arrays;

/**
 * Where one tile lies in the layer: its id (the patch oid), the size of its source image and the affine
 * that maps source pixels to world (layer) coordinates, in java.awt.geom.AffineTransform order
 * {a, b, c, d, e, f}: x_w = a*x + c*y + e, y_w = b*x + d*y + f. Immutable.
 */
public final class TileGeometry {

	public final String id;
	public final double width, height;
	private final double[] affine;
	/** Inverse linear part and translation, cached. */
	private final double ia, ib, ic, id_;

	public TileGeometry(final String id, final double width, final double height, final double[] affine) {
		if (affine.length != 6) throw new IllegalArgumentException("affine needs 6 numbers");
		if (!(width > 0 && height > 0)) throw new IllegalArgumentException("tile " + id + ": empty size");
		this.id = id;
		this.width = width;
		this.height = height;
		this.affine = affine.clone();
		final double det = affine[0] * affine[3] - affine[1] * affine[2];
		if (!(Math.abs(det) > 1e-12) || !Double.isFinite(det))
			throw new IllegalArgumentException("tile " + id + ": affine is not invertible");
		ia = affine[3] / det;
		ib = -affine[1] / det;
		ic = -affine[2] / det;
		id_ = affine[0] / det;
	}

	/** A tile placed by a translation only (the report's Table 1 offsets). */
	public static TileGeometry translated(final String id, final double width, final double height,
		final double x, final double y)
	{
		return new TileGeometry(id, width, height, new double[] { 1, 0, 0, 1, x, y });
	}

	/** The affine {a, b, c, d, e, f} (a copy). */
	public double[] affine() {
		return affine.clone();
	}

	/** World position of the tile's origin (e, f). */
	public double offsetX() {
		return affine[4];
	}

	public double offsetY() {
		return affine[5];
	}

	public boolean isTranslation() {
		return affine[0] == 1 && affine[1] == 0 && affine[2] == 0 && affine[3] == 1;
	}

	/** This tile moved by (dx, dy) in world coordinates, e.g. after a translation correction. */
	public TileGeometry shifted(final double dx, final double dy) {
		final double[] m = affine.clone();
		m[4] += dx;
		m[5] += dy;
		return new TileGeometry(id, width, height, m);
	}

	/** Source pixel -> world. */
	public void toWorld(final double x, final double y, final double[] out) {
		final double xw = affine[0] * x + affine[2] * y + affine[4];
		final double yw = affine[1] * x + affine[3] * y + affine[5];
		out[0] = xw;
		out[1] = yw;
	}

	/** World -> source pixel. */
	public void toLocal(final double xw, final double yw, final double[] out) {
		final double u = xw - affine[4], v = yw - affine[5];
		out[0] = ia * u + ic * v;
		out[1] = ib * u + id_ * v;
	}

	/** A world displacement expressed in this tile's pixel axes (the inverse linear part only). */
	public void vectorToLocal(final double dxw, final double dyw, final double[] out) {
		final double u = ia * dxw + ic * dyw;
		final double v = ib * dxw + id_ * dyw;
		out[0] = u;
		out[1] = v;
	}

	/** The tile's outline in world coordinates, counter-clockwise in source order: (0,0),(w,0),(w,h),(0,h). */
	public double[][] worldCorners() {
		final double[][] c = { { 0, 0 }, { width, 0 }, { width, height }, { 0, height } };
		final double[] p = new double[2];
		for (final double[] q : c) {
			toWorld(q[0], q[1], p);
			q[0] = p[0];
			q[1] = p[1];
		}
		return c;
	}

	@Override
	public String toString() {
		return "tile " + id + " " + width + "x" + height + " " + Arrays.toString(affine);
	}
}
