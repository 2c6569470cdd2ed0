package org.overlaplens.pipeline;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.overlaplens.io.RenderSpecsFile;
import org.overlaplens.render.ImageUrl;
import org.overlaplens.trakem2.TrakEM2Layer;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2Project;
import org.overlaplens.trakem2.TrakEM2ProjectReader;
import org.overlaplens.util.AtomicFiles;

/**
 * The tiles of a synthetic montage's project.xml as render's resolved tile specs: each tile referenced to a shared
 * identity affine, then placed by a TranslationModel2D at the patch's offset, images as file: URLs.
 */
final class RenderMontage {

	private RenderMontage() {}

	static Path write(final Path projectXml, final Path specs) {
		final TrakEM2Project p = TrakEM2ProjectReader.read(projectXml);
		final Map<String, Object> tiles = new LinkedHashMap<>();
		// every layer's tiles at its z (render's one layer per z)
		for (final TrakEM2Layer layer : p.layers()) for (final TrakEM2Patch patch : layer.patches()) {
			final double[] a = patch.affine();
			final Map<String, Object> t = new LinkedHashMap<>();
			t.put("tileId", patch.oid);
			t.put("z", layer.z);
			t.put("width", (double) patch.oWidth);
			t.put("height", (double) patch.oHeight);
			t.put("minIntensity", patch.min);
			t.put("maxIntensity", patch.max);
			final Map<String, Object> level = new LinkedHashMap<>();
			level.put("imageUrl", ImageUrl.of(patch.imagePath));
			final Map<String, Object> levels = new LinkedHashMap<>();
			levels.put("0", level);
			t.put("mipmapLevels", levels);
			final List<Object> list = new ArrayList<>();
			list.add(map("type", "ref", "refId", "identity"));
			list.add(map("type", "leaf", "className", "mpicbg.trakem2.transform.TranslationModel2D", "dataString", a[4] +
				" " + a[5]));
			t.put("transforms", map("type", "list", "specList", list));
			tiles.put(patch.oid, t);
		}
		final Map<String, Object> shared = new LinkedHashMap<>();
		shared.put("identity", map("id", "identity", "type", "leaf", "className",
			"mpicbg.trakem2.transform.AffineModel2D", "dataString", "1 0 0 1 0 0"));
		AtomicFiles.write(specs, RenderSpecsFile.encode(map("transformIdToSpecMap", shared, "tileIdToSpecMap", tiles)));
		return specs;
	}

	static Map<String, Object> map(final Object... kv) {
		final Map<String, Object> m = new LinkedHashMap<>();
		for (int i = 0; i < kv.length; i += 2) m.put((String) kv[i], kv[i + 1]);
		return m;
	}
}
