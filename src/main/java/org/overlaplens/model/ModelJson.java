package org.overlaplens.model;

import java.util.List;
import java.util.Map;

import org.overlaplens.OverlapLensException;

/**
 * Reads the "model" object of a result.json (schema in ../shared/spec/cli.md) into a {@link PointMap}
 * (distorted -> corrected tile pixels). Other model families add their "type" here.
 */
public final class ModelJson {

	private ModelJson() {}

	public static PointMap fromJson(final Map<String, Object> model, final Object file) {
		final String type = string(model, "type", file);
		switch (type) {
			case "division":
				final double[] c = numbers(model, "center", 2, file);
				final double k = number(model, "K", file);
				final int[] size = tileSize(model, file);
				return RadialDivisionModel.exact(size[0], size[1], k, c[0], c[1]);
			case "division2":
			case "brown":
			case "polynomial":
				return lensModel(model, file);
			default:
				throw OverlapLensException.inFile(file, "model type '" + type + "' is not known");
		}
	}

	/**
	 * The "model" object as a {@link LensModel} (any family; needs tile_size). The inverse of
	 * {@link LensModel#toJson()}.
	 */
	public static LensModel lensModel(final Map<String, Object> model, final Object file) {
		final String type = string(model, "type", file);
		final int[] size = tileSize(model, file);
		final int w = size[0], h = size[1];
		switch (type) {
			case "division": {
				final double[] c = numbers(model, "center", 2, file);
				return RadialDivisionModel.division(w, h, number(model, "K", file), c[0], c[1]);
			}
			case "division2": {
				final double[] c = numbers(model, "center", 2, file);
				return RadialDivisionModel.division2(w, h, number(model, "K1", file), number(model, "K2", file), c[0],
					c[1]);
			}
			case "brown":
				return new BrownConradyModel(w, h, new double[] { number(model, "k1", file), number(model, "k2", file),
					number(model, "p1", file), number(model, "p2", file) });
			case "polynomial": {
				final double d = number(model, "degree", file);
				if (d < 2 || d > 12 || d != Math.rint(d))
					throw OverlapLensException.inFile(file, "model.degree must be an integer from 2 to 12");
				final int n = PolynomialModel.termCount((int) d);
				final double[] a = numbers(model, "coefficients_x", n, file), b = numbers(model, "coefficients_y", n, file);
				final double[] p = new double[2 * n];
				System.arraycopy(a, 0, p, 0, n);
				System.arraycopy(b, 0, p, n, n);
				return new PolynomialModel(w, h, (int) d, p);
			}
			default:
				throw OverlapLensException.inFile(file, "model type '" + type + "' is not known");
		}
	}

	/** model.tile_size as {w, h}. */
	public static int[] tileSize(final Map<String, Object> model, final Object file) {
		final double[] s = numbers(model, "tile_size", 2, file);
		if (s[0] < 1 || s[1] < 1 || s[0] != Math.rint(s[0]) || s[1] != Math.rint(s[1]))
			throw OverlapLensException.inFile(file, "model.tile_size must be two positive integers");
		return new int[] { (int) s[0], (int) s[1] };
	}

	public static String string(final Map<String, Object> m, final String key, final Object file) {
		final Object v = m.get(key);
		if (!(v instanceof String)) throw OverlapLensException.inFile(file, "model." + key + " must be a string");
		return (String) v;
	}

	public static double number(final Map<String, Object> m, final String key, final Object file) {
		final Object v = m.get(key);
		if (!(v instanceof Number) || !Double.isFinite(((Number) v).doubleValue()))
			throw OverlapLensException.inFile(file, "model." + key + " must be a finite number");
		return ((Number) v).doubleValue();
	}

	public static double[] numbers(final Map<String, Object> m, final String key, final int n, final Object file) {
		final Object v = m.get(key);
		if (!(v instanceof List) || ((List<?>) v).size() != n)
			throw OverlapLensException.inFile(file, "model." + key + " must be an array of " + n + " numbers");
		final double[] out = new double[n];
		for (int i = 0; i < n; i++) {
			final Object o = ((List<?>) v).get(i);
			if (!(o instanceof Number) || !Double.isFinite(((Number) o).doubleValue()))
				throw OverlapLensException.inFile(file, "model." + key + " must be an array of " + n + " numbers");
			out[i] = ((Number) o).doubleValue();
		}
		return out;
	}
}
