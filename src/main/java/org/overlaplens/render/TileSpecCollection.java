package org.overlaplens.render;

import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.overlaplens.OverlapLensException;

/**
 * The tile specs of one render file, in one of the shapes render reads and writes: a plain array of tile specs
 * (what {@code .../z/{z}/tile-specs} returns), render's resolved tiles
 * ({@code {"transformIdToSpecMap": {id: spec}, "tileIdToSpecMap": {tileId: tile}}}, which shared transforms such
 * as a lens correction are referenced from), or {@code {"tileSpecs": [...], "transformSpecs": [...]}}. Tiles keep
 * their document order. The shape and every other member are kept for writing the specs back.
 */
public final class TileSpecCollection {

	/** How the file holds its tiles. */
	public enum Shape { ARRAY, TILE_SPECS, RESOLVED }

	public final Shape shape;
	private final List<TileSpec> tiles;
	/** Shared transforms by id (empty for a plain array). */
	private final Map<String, TransformSpec> shared;
	private final Map<String, Object> root;

	private TileSpecCollection(final Shape shape, final List<TileSpec> tiles, final Map<String, TransformSpec> shared,
		final Map<String, Object> root)
	{
		this.shape = shape;
		this.tiles = Collections.unmodifiableList(tiles);
		this.shared = Collections.unmodifiableMap(shared);
		this.root = root;
	}

	/** @param json the parsed file (io/Json); file names it in messages */
	@SuppressWarnings("unchecked")
	public static TileSpecCollection parse(final Object json, final Object file) {
		final List<TileSpec> tiles = new ArrayList<>();
		final Map<String, TransformSpec> shared = new LinkedHashMap<>();
		if (json instanceof List) {
			int i = 0;
			for (final Object t : (List<Object>) json) tiles.add(TileSpec.parse(t, file, "#" + i++));
			return checked(new TileSpecCollection(Shape.ARRAY, tiles, shared, null), file);
		}
		if (!(json instanceof Map)) throw OverlapLensException.inFile(file, "is not render tile specs (an array of " +
			"tile specs or an object with \"tileIdToSpecMap\" or \"tileSpecs\")");
		final Map<String, Object> root = new LinkedHashMap<>((Map<String, Object>) json);
		final Shape shape;
		if (root.get("tileIdToSpecMap") instanceof Map) {
			shape = Shape.RESOLVED;
			for (final Map.Entry<String, Object> e : ((Map<String, Object>) root.get("tileIdToSpecMap")).entrySet())
				tiles.add(TileSpec.parse(e.getValue(), file, e.getKey()));
			final Object ts = root.get("transformIdToSpecMap");
			if (ts != null && !(ts instanceof Map)) throw OverlapLensException.inFile(file, "\"transformIdToSpecMap\" must be an object");
			if (ts != null) for (final Map.Entry<String, Object> e : ((Map<String, Object>) ts).entrySet())
				shared.put(e.getKey(), TransformSpec.parse(e.getValue(), file, "transform " + e.getKey()));
		}
		else if (root.get("tileSpecs") instanceof List) {
			shape = Shape.TILE_SPECS;
			int i = 0;
			for (final Object t : (List<Object>) root.get("tileSpecs")) tiles.add(TileSpec.parse(t, file, "#" + i++));
			final Object ts = root.get("transformSpecs");
			if (ts != null && !(ts instanceof List)) throw OverlapLensException.inFile(file, "\"transformSpecs\" must be an array");
			if (ts != null) {
				int k = 0;
				for (final Object o : (List<Object>) ts) {
					final TransformSpec s = TransformSpec.parse(o, file, "transformSpecs[" + k++ + "]");
					if (s.id() == null) throw OverlapLensException.inFile(file, "transformSpecs[" + (k - 1) + "] has no \"id\"");
					shared.put(s.id(), s);
				}
			}
		}
		else if (root.containsKey("mipmapLevels")) {
			// a single tile spec
			tiles.add(TileSpec.parse(root, file, "#0"));
			return checked(new TileSpecCollection(Shape.ARRAY, tiles, shared, null), file);
		}
		else throw OverlapLensException.inFile(file, "is not render tile specs: an object needs \"tileIdToSpecMap\" " +
			"(render's resolved tiles) or \"tileSpecs\"");
		return checked(new TileSpecCollection(shape, tiles, shared, root), file);
	}

	private static TileSpecCollection checked(final TileSpecCollection c, final Object file) {
		if (c.tiles.isEmpty()) throw OverlapLensException.inFile(file, "holds no tile specs");
		final java.util.Set<String> ids = new java.util.HashSet<>();
		for (final TileSpec t : c.tiles)
			if (!ids.add(t.tileId)) throw OverlapLensException.inFile(file, "tile id \"" + t.tileId + "\" appears twice");
		// every reference must resolve, so a bad file fails here, not half-way through a run
		for (final TileSpec t : c.tiles) t.transforms.leaves(c.shared, file, "tile " + t.tileId);
		return c;
	}

	public List<TileSpec> tiles() {
		return tiles;
	}

	/** Shared (referenced) transforms by id. */
	public Map<String, TransformSpec> shared() {
		return shared;
	}

	/** The file's JSON in its shape, with each tile written as {@code tileJson} (in tile order) gives it. */
	public Object toJson(final List<Map<String, Object>> tileJson) {
		if (tileJson.size() != tiles.size()) throw new IllegalArgumentException("one JSON object per tile");
		if (shape == Shape.ARRAY) return new ArrayList<Object>(tileJson);
		final Map<String, Object> m = new LinkedHashMap<>(root);
		if (shape == Shape.RESOLVED) {
			final Map<String, Object> byId = new LinkedHashMap<>();
			for (int i = 0; i < tiles.size(); i++) byId.put(tiles.get(i).tileId, tileJson.get(i));
			m.put("tileIdToSpecMap", byId);
		}
		else m.put("tileSpecs", new ArrayList<Object>(tileJson));
		return m;
	}
}
