package org.overlaplens.model;

import java.util.Locale;

/**
 * How one tile's corrected pixels are placed in the montage: g = A (u - m) + m + t, with m the tile
 * middle. Parameters per tile are (tx, ty) then the linear part in pixel units (a change of 1 moves a
 * point at distance R = half the tile width from the middle by about 1 px), so all are of one scale:
 * translation (tx, ty) - the report's offsets; rigid (+ angle R); similarity (+ a R, b R with
 * A = [[1+a, -b], [b, 1+a]]); affine (+ four entries of A - I, times R). The first tile's placement is
 * held fixed (the gauge); the correction has no linear part of its own, so nothing can be traded.
 */
public enum TilePlacement {
	TRANSLATION(2), RIGID(3), SIMILARITY(4), AFFINE(6);

	/** Parameters per tile. */
	public final int count;

	TilePlacement(final int count) {
		this.count = count;
	}

	/** As spelled by {@code --tile-model} and result.json. */
	public String label() {
		return name().toLowerCase(Locale.ROOT);
	}

	@Override
	public String toString() {
		return label();
	}

	/** The placement of this spelling, or null. */
	public static TilePlacement parse(final String s) {
		for (final TilePlacement t : values()) if (t.label().equals(s)) return t;
		return null;
	}

	/** The parameters of a tile whose origin sits at the given offset (A = I). */
	public double[] fromOffset(final double ox, final double oy) {
		final double[] q = new double[count];
		q[0] = ox;
		q[1] = oy;
		return q;
	}

	/** The 2x2 linear part A (row-major) from parameters q[o..o+count). */
	public void linear(final double[] q, final int o, final double r, final double[] a) {
		switch (this) {
			case TRANSLATION:
				a[0] = 1; a[1] = 0; a[2] = 0; a[3] = 1;
				break;
			case RIGID: {
				final double c = Math.cos(q[o + 2] / r), s = Math.sin(q[o + 2] / r);
				a[0] = c; a[1] = -s; a[2] = s; a[3] = c;
				break;
			}
			case SIMILARITY: {
				final double p = q[o + 2] / r, b = q[o + 3] / r;
				a[0] = 1 + p; a[1] = -b; a[2] = b; a[3] = 1 + p;
				break;
			}
			default:
				a[0] = 1 + q[o + 2] / r; a[1] = q[o + 3] / r; a[2] = q[o + 4] / r; a[3] = 1 + q[o + 5] / r;
		}
	}

	/** d A / d q_(o+2+k) for k = 0 .. count-3, each row-major 2x2 into da[k]. */
	public void linearDerivative(final double[] q, final int o, final double r, final double[][] da) {
		switch (this) {
			case TRANSLATION:
				break;
			case RIGID: {
				final double c = Math.cos(q[o + 2] / r) / r, s = Math.sin(q[o + 2] / r) / r;
				set(da[0], -s, -c, c, -s);
				break;
			}
			case SIMILARITY:
				set(da[0], 1 / r, 0, 0, 1 / r);
				set(da[1], 0, -1 / r, 1 / r, 0);
				break;
			default:
				set(da[0], 1 / r, 0, 0, 0);
				set(da[1], 0, 1 / r, 0, 0);
				set(da[2], 0, 0, 1 / r, 0);
				set(da[3], 0, 0, 0, 1 / r);
		}
	}

	private static void set(final double[] d, final double a, final double b, final double c, final double e) {
		d[0] = a; d[1] = b; d[2] = c; d[3] = e;
	}

	/** The placement A (u - m) + m + t as an affine in {@link Affine2D} order. */
	public double[] affine(final double[] q, final int o, final double mx, final double my, final double r) {
		final double[] a = new double[4];
		linear(q, o, r, a);
		return new double[] { a[0], a[2], a[1], a[3], mx + q[o] - (a[0] * mx + a[1] * my), my + q[o + 1] - (a[2] * mx +
			a[3] * my) };
	}

	/** Montage position of tile point (x, y): A (u - m) + m + t. */
	public void apply(final double[] q, final int o, final double mx, final double my, final double r,
		final double x, final double y, final double[] out)
	{
		final double[] a = new double[4];
		linear(q, o, r, a);
		final double ux = x - mx, uy = y - my;
		out[0] = a[0] * ux + a[1] * uy + mx + q[o];
		out[1] = a[2] * ux + a[3] * uy + my + q[o + 1];
	}
}
