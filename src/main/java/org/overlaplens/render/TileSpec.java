package org.overlaplens.render;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.overlaplens.OverlapLensException;

/**
 * One tile spec of render: {@code tileId}, {@code z}, {@code width}, {@code height}, the level-0 image of
 * {@code mipmapLevels} ({@code {"0": {"imageUrl": "file:..."}}}), optional {@code minIntensity} /
 * {@code maxIntensity}, and {@code transforms} (a list spec, or in older files a plain array of specs) that map
 * the tile's pixels to the section's world coordinates. All members are kept, so the spec can be written back
 * with only the image and the transforms changed.
 */
public final class TileSpec {

	private final Map<String, Object> members;
	public final String tileId;
	public final double z;
	public final int width, height;
	/** NaN when absent. */
	public final double minIntensity, maxIntensity;
	/** mipmapLevels["0"].imageUrl as written. */
	public final String imageUrl;
	public final TransformSpec transforms;

	private TileSpec(final Map<String, Object> members, final String tileId, final double z, final int width,
		final int height, final double minIntensity, final double maxIntensity, final String imageUrl,
		final TransformSpec transforms)
	{
		this.members = members;
		this.tileId = tileId;
		this.z = z;
		this.width = width;
		this.height = height;
		this.minIntensity = minIntensity;
		this.maxIntensity = maxIntensity;
		this.imageUrl = imageUrl;
		this.transforms = transforms;
	}

	/** @param fallbackId the tile's key in tileIdToSpecMap, or its index in an array, for a spec without tileId */
	@SuppressWarnings("unchecked")
	public static TileSpec parse(final Object json, final Object file, final String fallbackId) {
		if (!(json instanceof Map)) throw OverlapLensException.inFile(file, "tile spec " + fallbackId + " is not a JSON object");
		final Map<String, Object> m = new LinkedHashMap<>((Map<String, Object>) json);
		final Object idv = m.get("tileId");
		if (idv != null && !(idv instanceof String)) throw OverlapLensException.inFile(file, "tile spec " + fallbackId +
			": \"tileId\" must be a string");
		final String id = idv == null ? fallbackId : (String) idv;
		final String where = "tile " + id;
		final int w = size(m, "width", file, where), h = size(m, "height", file, where);
		final Object zv = m.get("z");
		if (zv != null && !(zv instanceof Number)) throw OverlapLensException.inFile(file, where + ": \"z\" must be a number");
		final double z = zv == null ? 0 : ((Number) zv).doubleValue();
		final Object levels = m.get("mipmapLevels");
		if (!(levels instanceof Map) || !(((Map<String, Object>) levels).get("0") instanceof Map))
			throw OverlapLensException.inFile(file, where + ": no mipmapLevels \"0\" (the full-resolution image)");
		final Object url = ((Map<String, Object>) ((Map<String, Object>) levels).get("0")).get("imageUrl");
		if (!(url instanceof String) || ((String) url).isEmpty())
			throw OverlapLensException.inFile(file, where + ": mipmapLevels \"0\" has no \"imageUrl\"");
		final Object t = m.get("transforms");
		final TransformSpec transforms;
		if (t == null) transforms = TransformSpec.list(new ArrayList<>());
		else if (t instanceof List) {
			// older files: a plain array of specs
			final List<TransformSpec> specs = new ArrayList<>();
			int i = 0;
			for (final Object o : (List<Object>) t) specs.add(TransformSpec.parse(o, file, where + " transforms[" + i++ + "]"));
			transforms = TransformSpec.list(specs);
		}
		else transforms = TransformSpec.parse(t, file, where + " transforms");
		return new TileSpec(m, id, z, w, h, number(m, "minIntensity", file, where), number(m, "maxIntensity", file,
			where), (String) url, transforms);
	}

	private static int size(final Map<String, Object> m, final String key, final Object file, final String where) {
		final Object v = m.get(key);
		if (!(v instanceof Number)) throw OverlapLensException.inFile(file, where + ": \"" + key +
			"\" (the image's size in pixels) is missing");
		final double d = ((Number) v).doubleValue();
		if (!(d >= 1) || d != Math.rint(d) || d > Integer.MAX_VALUE)
			throw OverlapLensException.inFile(file, where + ": \"" + key + "\" must be a positive integer, is " + v);
		return (int) d;
	}

	private static double number(final Map<String, Object> m, final String key, final Object file, final String where) {
		final Object v = m.get(key);
		if (v == null) return Double.NaN;
		if (!(v instanceof Number)) throw OverlapLensException.inFile(file, where + ": \"" + key + "\" must be a number");
		return ((Number) v).doubleValue();
	}

	/**
	 * The JSON object with the level-0 image replaced by {@code newImageUrl} (other levels and masks dropped:
	 * they show the old pixels) and the transforms replaced by {@code newTransforms} (then without the bounding box
	 * minX..maxY, which the old transforms gave); every other member kept.
	 */
	public Map<String, Object> toJson(final String newImageUrl, final TransformSpec newTransforms) {
		final Map<String, Object> m = new LinkedHashMap<>(members);
		if (newImageUrl != null) {
			final Map<String, Object> level = new LinkedHashMap<>();
			level.put("imageUrl", newImageUrl);
			final Map<String, Object> levels = new LinkedHashMap<>();
			levels.put("0", level);
			m.put("mipmapLevels", levels);
		}
		if (newTransforms != null) {
			m.put("transforms", newTransforms.toJson());
			// the bounding box came from the old transforms; render derives it again where it is missing
			for (final String k : new String[] { "minX", "minY", "maxX", "maxY" }) m.remove(k);
		}
		return m;
	}

	/** The JSON object as read (transforms in the form they were read, lists as lists). */
	public Map<String, Object> toJson() {
		return new LinkedHashMap<>(members);
	}
}
