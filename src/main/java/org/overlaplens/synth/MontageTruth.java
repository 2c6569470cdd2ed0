package org.overlaplens.synth;

import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.overlaplens.OverlapLensException;
import org.overlaplens.model.LensFamily;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.model.ModelJson;

/**
 * The ground truth of a synthetic montage, as written to truth.json (by io.TruthFile): the distortion model (same
 * "model" object as result.json, so {@link ModelJson} reads it), the true offset of every tile, the
 * offsets written to the project XML (which differ by --offset-error), and how the tiles were made.
 * Tile ids are the patches' oids in project.xml, the ids result.json and matches.csv use.
 * <p>
 * Geometry: world = true offset + x_u(x_d), where x_d is a raw tile pixel (pixel centres at integer
 * coordinates) and x_u the division model, eq. (1)-(2).
 */
public final class MontageTruth {

	/** One tile: its id (patch oid), title, file (relative to the project folder), grid place, offsets. */
	public static final class TileTruth {
		public final String id, title, file;
		public final int row, column;
		public final double x, y, xmlX, xmlY;

		public TileTruth(final String id, final String title, final String file, final int row, final int column,
			final double x, final double y, final double xmlX, final double xmlY)
		{
			this.id = id;
			this.title = title;
			this.file = file;
			this.row = row;
			this.column = column;
			this.x = x;
			this.y = y;
			this.xmlX = xmlX;
			this.xmlY = xmlY;
		}
	}

	public final double k, centerX, centerY;
	public final int tileWidth, tileHeight, columns, rows, bitDepth, supersampling;
	public final double noise, offsetError;
	public final long seed;
	/** Folder of the texture images, or null when none was used. */
	public final String texture;
	private final List<TileTruth> tiles;
	/**
	 * With a real calibration's field instead of the division model (synth --distortion): what
	 * truth.json's "distortion" holds (source, index, id, data string, frame, scale, removed affine, the
	 * field's size); null otherwise. The division "model" then has K = 0 (no division distortion on top).
	 */
	private final Map<String, Object> distortion;

	public MontageTruth(final double k, final double centerX, final double centerY, final int tileWidth, final int tileHeight,
		final int columns, final int rows, final int bitDepth, final int supersampling, final double noise,
		final double offsetError, final long seed, final String texture, final List<TileTruth> tiles)
	{
		this(k, centerX, centerY, tileWidth, tileHeight, columns, rows, bitDepth, supersampling, noise, offsetError, seed,
			texture, tiles, null);
	}

	/** The same with the description of a calibration field ({@link #distortion()}), or null. */
	public MontageTruth(final double k, final double centerX, final double centerY, final int tileWidth, final int tileHeight,
		final int columns, final int rows, final int bitDepth, final int supersampling, final double noise,
		final double offsetError, final long seed, final String texture, final List<TileTruth> tiles,
		final Map<String, Object> distortion)
	{
		this.distortion = distortion == null ? null : Collections.unmodifiableMap(new LinkedHashMap<>(distortion));
		this.k = k;
		this.centerX = centerX;
		this.centerY = centerY;
		this.tileWidth = tileWidth;
		this.tileHeight = tileHeight;
		this.columns = columns;
		this.rows = rows;
		this.bitDepth = bitDepth;
		this.supersampling = supersampling;
		this.noise = noise;
		this.offsetError = offsetError;
		this.seed = seed;
		this.texture = texture;
		this.tiles = Collections.unmodifiableList(new ArrayList<>(tiles));
	}

	public List<TileTruth> tiles() {
		return tiles;
	}

	/** The true distortion (distorted -> undistorted tile pixels). */
	public RadialDivisionModel model() {
		return RadialDivisionModel.exact(tileWidth, tileHeight, k, centerX, centerY);
	}

	/** truth.json's "distortion" object (a calibration field), or null when the division model is the truth. */
	public Map<String, Object> distortion() {
		return distortion;
	}

	public String layout() {
		return columns + "x" + rows;
	}

	public TileTruth tile(final String id) {
		for (final TileTruth t : tiles) if (t.id.equals(id)) return t;
		throw new IllegalArgumentException("no tile with id " + id);
	}

	/** True offsets by tile id (as result.json's "offsets"). */
	public Map<String, double[]> offsets() {
		final Map<String, double[]> m = new LinkedHashMap<>();
		for (final TileTruth t : tiles) m.put(t.id, new double[] { t.x, t.y });
		return m;
	}

	/** Offsets written to project.xml by tile id. */
	public Map<String, double[]> xmlOffsets() {
		final Map<String, double[]> m = new LinkedHashMap<>();
		for (final TileTruth t : tiles) m.put(t.id, new double[] { t.xmlX, t.xmlY });
		return m;
	}

	public Map<String, Object> toJson() {
		final Map<String, Object> m = new LinkedHashMap<>();
		m.put("generator", "overlap-lens synth");
		final Map<String, Object> model = new LinkedHashMap<>();
		model.put("type", LensFamily.DIVISION.toString());
		model.put("K", k);
		model.put("center", new double[] { centerX, centerY });
		model.put("tile_size", new int[] { tileWidth, tileHeight });
		m.put("model", model);
		if (distortion == null)
			m.put("geometry", "world = offset + x_u(x_d), x_u = center + (x_d - center) / (1 + K r^2), " +
				"pixel centres at integer coordinates");
		else {
			m.put("geometry", "world = offset + x_u(x_d), x_u = x_d + C_t(x_d) - A(x_d), C_t(x_d) = (C(s x_d + o) - o) / s " +
				"the calibration C of \"distortion\" in tile pixels, A its least-squares affine on a 41x41 grid; " +
				"pixel centres at integer coordinates");
			m.put("distortion", distortion);
		}
		m.put("tile_size", new int[] { tileWidth, tileHeight });
		m.put("layout", layout());
		m.put("bit_depth", bitDepth);
		m.put("noise_sigma", noise);
		m.put("noise_units", "fraction of the full grey range");
		m.put("supersampling", supersampling);
		m.put("seed", seed);
		m.put("offset_error_px", offsetError);
		m.put("texture", texture);
		final Map<String, Object> offsets = new LinkedHashMap<>(), xml = new LinkedHashMap<>();
		final List<Object> list = new ArrayList<>();
		for (final TileTruth t : tiles) {
			offsets.put(t.id, new double[] { t.x, t.y });
			xml.put(t.id, new double[] { t.xmlX, t.xmlY });
			final Map<String, Object> o = new LinkedHashMap<>();
			o.put("id", t.id);
			o.put("title", t.title);
			o.put("file", t.file);
			o.put("row", t.row);
			o.put("column", t.column);
			list.add(o);
		}
		m.put("offsets", offsets);
		m.put("xml_offsets", xml);
		m.put("tiles", list);
		return m;
	}

	@SuppressWarnings("unchecked")
	public static MontageTruth fromJson(final Map<String, Object> m, final Object file) {
		final Object mo = m.get("model");
		if (!(mo instanceof Map)) throw OverlapLensException.inFile(file, "truth.json needs a \"model\" object");
		final Map<String, Object> model = (Map<String, Object>) mo;
		if (!LensFamily.DIVISION.toString().equals(model.get("type")))
			throw OverlapLensException.inFile(file, "truth model type must be \"division\"");
		final double k = ModelJson.number(model, "K", file);
		final double[] c = ModelJson.numbers(model, "center", 2, file);
		final int[] size = ModelJson.tileSize(model, file);
		final String[] layout = string(m, "layout", file).split("x");
		if (layout.length != 2) throw OverlapLensException.inFile(file, "layout must look like 2x2");
		final Object off = m.get("offsets"), xml = m.get("xml_offsets"), list = m.get("tiles");
		if (!(off instanceof Map) || !(xml instanceof Map) || !(list instanceof List))
			throw OverlapLensException.inFile(file, "truth.json needs \"offsets\", \"xml_offsets\" and \"tiles\"");
		final List<TileTruth> tiles = new ArrayList<>();
		for (final Object o : (List<Object>) list) {
			if (!(o instanceof Map)) throw OverlapLensException.inFile(file, "each of \"tiles\" must be an object");
			final Map<String, Object> t = (Map<String, Object>) o;
			final String id = string(t, "id", file);
			final double[] p = pair(((Map<String, Object>) off).get(id), "offsets." + id, file);
			final double[] q = pair(((Map<String, Object>) xml).get(id), "xml_offsets." + id, file);
			tiles.add(new TileTruth(id, string(t, "title", file), string(t, "file", file), integer(t, "row", file),
				integer(t, "column", file), p[0], p[1], q[0], q[1]));
		}
		final Object tex = m.get("texture"), dist = m.get("distortion");
		if (dist != null && !(dist instanceof Map)) throw OverlapLensException.inFile(file, "\"distortion\" must be an object");
		return new MontageTruth(k, c[0], c[1], size[0], size[1], parseInt(layout[0], file), parseInt(layout[1], file),
			integer(m, "bit_depth", file), integer(m, "supersampling", file), number(m, "noise_sigma", file),
			number(m, "offset_error_px", file), (long) number(m, "seed", file), tex instanceof String ? (String) tex : null,
			tiles, (Map<String, Object>) dist);
	}

	private static String string(final Map<String, Object> m, final String key, final Object file) {
		final Object v = m.get(key);
		if (!(v instanceof String)) throw OverlapLensException.inFile(file, key + " must be a string");
		return (String) v;
	}

	private static double number(final Map<String, Object> m, final String key, final Object file) {
		final Object v = m.get(key);
		if (!(v instanceof Number) || !Double.isFinite(((Number) v).doubleValue()))
			throw OverlapLensException.inFile(file, key + " must be a finite number");
		return ((Number) v).doubleValue();
	}

	private static int integer(final Map<String, Object> m, final String key, final Object file) {
		final double v = number(m, key, file);
		if (v != Math.rint(v) || Math.abs(v) > Integer.MAX_VALUE)
			throw OverlapLensException.inFile(file, key + " must be an integer");
		return (int) v;
	}

	private static int parseInt(final String s, final Object file) {
		try {
			return Integer.parseInt(s.trim());
		}
		catch (final NumberFormatException e) {
			throw OverlapLensException.inFile(file, "layout must look like 2x2");
		}
	}

	private static double[] pair(final Object v, final String what, final Object file) {
		if (v instanceof List && ((List<?>) v).size() == 2 && ((List<?>) v).get(0) instanceof Number &&
			((List<?>) v).get(1) instanceof Number)
			return new double[] { ((Number) ((List<?>) v).get(0)).doubleValue(), ((Number) ((List<?>) v).get(1)).doubleValue() };
		throw OverlapLensException.inFile(file, what + " must be an array of 2 numbers");
	}
}
