package org.overlaplens.pipeline;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

import org.overlaplens.io.RenderSpecsFile;
import org.overlaplens.render.ImageUrl;
import org.overlaplens.render.TilePlacementSpec;
import org.overlaplens.render.TileSpec;
import org.overlaplens.render.TileSpecCollection;
import org.overlaplens.render.TransformSpec;
import org.overlaplens.trakem2.CoordinateTransformSpec;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2Project;
import org.overlaplens.trakem2.TrakEM2ProjectBuilder;
import org.overlaplens.trakem2.TrakEM2ProjectReader;

/**
 * The montage a command reads, from a TrakEM2 project or from render tile specs (JSON, told apart by their
 * first character), always as a {@link TrakEM2Project}: render tiles become one layer per z (ascending), patches
 * in file order titled by tileId, placed by the product of their trailing affine and translation transforms;
 * transforms before those (a lens correction) become the patch's coordinate transforms.
 */
public final class MontageInput {

	public final TrakEM2Project project;
	/** The render specs, or null for a TrakEM2 project. */
	public final TileSpecCollection render;
	/** Patch oid -> its render tile (empty for a TrakEM2 project). */
	private final Map<String, TileSpec> tiles;

	private MontageInput(final TrakEM2Project project, final TileSpecCollection render, final Map<String, TileSpec> tiles) {
		this.project = project;
		this.render = render;
		this.tiles = Collections.unmodifiableMap(tiles);
	}

	public static MontageInput read(final Path file) {
		final byte[] bytes = RenderSpecsFile.readBytes(file);
		if (!RenderSpecsFile.isJson(bytes))
			return new MontageInput(TrakEM2ProjectReader.parse(file, bytes), null, Collections.emptyMap());
		final TileSpecCollection specs = RenderSpecsFile.parse(file, bytes);
		final Path folder = file.toAbsolutePath().getParent();
		final TreeMap<Double, List<TileSpec>> byZ = new TreeMap<>();
		for (final TileSpec t : specs.tiles()) byZ.computeIfAbsent(t.z, z -> new ArrayList<>()).add(t);
		final TrakEM2ProjectBuilder b = new TrakEM2ProjectBuilder();
		final List<TileSpec> order = new ArrayList<>();
		for (final Map.Entry<Double, List<TileSpec>> e : byZ.entrySet()) {
			final List<TrakEM2ProjectBuilder.Patch> layer = b.layer(e.getKey());
			for (final TileSpec t : e.getValue()) {
				final TilePlacementSpec p = TilePlacementSpec.of(t, specs.shared(), file);
				final List<CoordinateTransformSpec> cts = new ArrayList<>();
				for (final TransformSpec leaf : p.nonAffine) cts.add(CoordinateTransformSpec.ict(leaf.className(), leaf.dataString()));
				layer.add(new TrakEM2ProjectBuilder.Patch(t.tileId, ImageUrl.toPath(t.imageUrl, folder, file, t.tileId),
					t.width, t.height, p.affine, t.minIntensity, t.maxIntensity, cts));
				order.add(t);
			}
		}
		final TrakEM2Project project = b.build(file, file.getFileName().toString());
		final Map<String, TileSpec> tiles = new LinkedHashMap<>();
		final List<TrakEM2Patch> patches = project.patches();
		for (int i = 0; i < patches.size(); i++) tiles.put(patches.get(i).oid, order.get(i));
		return new MontageInput(project, specs, tiles);
	}

	/** The render tile of a patch (null for a TrakEM2 project). */
	public TileSpec tileOf(final TrakEM2Patch patch) {
		return tiles.get(patch.oid);
	}
}
