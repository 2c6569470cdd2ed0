package org.overlaplens.model;

/**
 * Plane affines as 6 numbers in java.awt.geom.AffineTransform order {a, b, c, d, e, f}: x' = a x + c y + e,
 * y' = b x + d y + f (TrakEM2's patch {@code transform}, docs/trakem2.md). Static helpers on plain arrays.
 */
public final class Affine2D {

	private Affine2D() {}

	/** The identity. */
	public static double[] identity() {
		return new double[] { 1, 0, 0, 1, 0, 0 };
	}

	/** outer after inner: x -> outer(inner(x)). */
	public static double[] compose(final double[] outer, final double[] inner) {
		final double[] o = outer, i = inner;
		return new double[] { o[0] * i[0] + o[2] * i[1], o[1] * i[0] + o[3] * i[1], o[0] * i[2] + o[2] * i[3],
			o[1] * i[2] + o[3] * i[3], o[0] * i[4] + o[2] * i[5] + o[4], o[1] * i[4] + o[3] * i[5] + o[5] };
	}

	/** The inverse; throws IllegalArgumentException for a singular affine. */
	public static double[] invert(final double[] m) {
		final double det = m[0] * m[3] - m[1] * m[2];
		if (!(Math.abs(det) > 1e-300) || !Double.isFinite(det)) throw new IllegalArgumentException("singular affine");
		final double a = m[3] / det, b = -m[1] / det, c = -m[2] / det, d = m[0] / det;
		return new double[] { a, b, c, d, -(a * m[4] + c * m[5]), -(b * m[4] + d * m[5]) };
	}

	/** m applied to (x, y), into out. */
	public static void apply(final double[] m, final double x, final double y, final double[] out) {
		final double u = m[0] * x + m[2] * y + m[4], v = m[1] * x + m[3] * y + m[5];
		out[0] = u;
		out[1] = v;
	}
}
