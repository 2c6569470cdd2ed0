package org.overlaplens.model;

import java.util.List;
import java.util.Map;

import org.overlaplens.OverlapLensException;

/**
 * Reads the "model" object of a result.json (one object per {@link LensFamily}) into a {@link PointMap}
 * (distorted -> corrected tile pixels). The families and their fields are {@link LensFamily}'s.
 */
public final class ModelJson {

	private ModelJson() {}

	public static PointMap fromJson(final Map<String, Object> model, final Object file) {
		final String type = string(model, "type", file);
		final LensFamily family = LensFamily.find(type);
		if (family == null) throw OverlapLensException.inFile(file, "model type '" + type + "' is not known");
		if (family == LensFamily.DIVISION) {
			// K and the centre exactly as written (the report's values), read before the tile size
			final double[] c = numbers(model, "center", 2, file);
			final double k = number(model, "K", file);
			final int[] size = tileSize(model, file);
			return RadialDivisionModel.exact(size[0], size[1], k, c[0], c[1]);
		}
		return lensModel(model, file);
	}

	/**
	 * The "model" object as a {@link LensModel} (any family; needs tile_size). The inverse of
	 * {@link LensModel#toJson()}; each family reads its own fields ({@link LensFamily}).
	 */
	public static LensModel lensModel(final Map<String, Object> model, final Object file) {
		final String type = string(model, "type", file);
		final int[] size = tileSize(model, file);
		final LensFamily family = LensFamily.find(type);
		if (family == null) throw OverlapLensException.inFile(file, "model type '" + type + "' is not known");
		return family.read(size[0], size[1], model, file);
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
