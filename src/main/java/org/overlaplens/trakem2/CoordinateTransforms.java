package org.overlaplens.trakem2;

import java.util.ArrayList;
import java.util.List;

import org.overlaplens.model.PointMap;

/**
 * Evaluates the coordinate-transform classes OverlapLens knows, so that the bounding box of a patch
 * that already has a CT can be recomputed: TrakEM2's NonLinearTransform, mpicbg's AffineModel2D,
 * TranslationModel2D and PolynomialTransform2D, and lists of these.
 */
public final class CoordinateTransforms {

	private CoordinateTransforms() {}

	/**
	 * @throws IllegalArgumentException for a class OverlapLens cannot evaluate or a bad data string
	 */
	public static PointMap toPointMap(final CoordinateTransformSpec spec) {
		if (spec.isList()) {
			final List<PointMap> maps = new ArrayList<>();
			for (final CoordinateTransformSpec c : spec.children) maps.add(toPointMap(c));
			return (x, y, out) -> {
				out[0] = x;
				out[1] = y;
				for (final PointMap m : maps) m.apply(out[0], out[1], out);
			};
		}
		final String cls = spec.className;
		if (NonLinearTransform.CLASS_NAME.equals(cls) || NonLinearTransform.MPICBG_CLASS_NAME.equals(cls))
			return NonLinearTransform.parse(spec.data);
		final double[] v = numbers(spec.data, cls);
		switch (cls) {
			case "mpicbg.trakem2.transform.AffineModel2D":
				need(v, 6, cls);
				return (x, y, out) -> {
					final double xx = v[0] * x + v[2] * y + v[4];
					out[1] = v[1] * x + v[3] * y + v[5];
					out[0] = xx;
				};
			case "mpicbg.trakem2.transform.TranslationModel2D":
				need(v, 2, cls);
				return (x, y, out) -> {
					out[0] = x + v[0];
					out[1] = y + v[1];
				};
			case "mpicbg.trakem2.transform.PolynomialTransform2D":
				return polynomial(v, cls);
			default:
				throw new IllegalArgumentException("coordinate transform class '" + cls + "' is not known to OverlapLens");
		}
	}

	/** Coefficients of x' then of y', over 1, x, y, x^2, xy, y^2, x^3, ... */
	private static PointMap polynomial(final double[] v, final String cls) {
		final int l = v.length / 2;
		int d = 0;
		while ((d + 1) * (d + 2) / 2 < l) d++;
		if (v.length % 2 != 0 || (d + 1) * (d + 2) / 2 != l)
			throw new IllegalArgumentException(cls + " has " + v.length + " coefficients, not those of a full polynomial");
		final int degree = d;
		return (x, y, out) -> {
			double sx = 0, sy = 0;
			int k = 0;
			for (int i = 0; i <= degree; i++)
				for (int j = i; j >= 0; j--) {
					final double m = Math.pow(x, j) * Math.pow(y, i - j);
					sx += v[k] * m;
					sy += v[l + k] * m;
					k++;
				}
			out[0] = sx;
			out[1] = sy;
		};
	}

	private static double[] numbers(final String data, final String cls) {
		final String t = data.trim();
		if (t.isEmpty()) throw new IllegalArgumentException(cls + " has an empty data string");
		final String[] f = t.split("\\s+");
		final double[] v = new double[f.length];
		for (int i = 0; i < f.length; i++) {
			try {
				v[i] = Double.parseDouble(f[i]);
			}
			catch (final NumberFormatException e) {
				throw new IllegalArgumentException(cls + " data field " + (i + 1) + " is not a number: '" + f[i] + "'");
			}
		}
		return v;
	}

	private static void need(final double[] v, final int n, final String cls) {
		if (v.length != n) throw new IllegalArgumentException(cls + " needs " + n + " numbers, has " + v.length);
	}
}
