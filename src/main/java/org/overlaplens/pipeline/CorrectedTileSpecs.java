package org.overlaplens.pipeline;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collection;
import java.util.Collections;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

import org.overlaplens.render.TilePlacementSpec;
import org.overlaplens.render.TileSpec;
import org.overlaplens.render.TransformSpec;
import org.overlaplens.trakem2.TrakEM2Patch;

/**
 * corrected_tiles.json, estimate's corrected project in render's form when it read render tile specs: the
 * input specs in their own shape, each tile's transforms the written correction C' (a leaf labelled "lens",
 * render_transform.json's data string) followed, for a tile the fit placed, by its placement as an
 * {@code AffineModel2D} ("m00 m10 m01 m11 m02 m12", the same numbers as corrected.xml's patch affine after its
 * transform: result.json's corrected_placements), else by its own transforms without an earlier lens correction.
 */
final class CorrectedTileSpecs {

	private CorrectedTileSpecs() {}

	/**
	 * @param placed oids whose placement corrected.xml holds (their spec gets it too)
	 */
	static Object of(final MontageInput in, final Path file, final String lensData,
		final Map<String, double[]> placements, final Collection<String> placed)
	{
		final Map<TileSpec, String> oids = new HashMap<>();
		for (final TrakEM2Patch p : in.project.patches()) oids.put(in.tileOf(p), p.oid);
		final List<Map<String, Object>> out = new ArrayList<>();
		for (final TileSpec t : in.render.tiles()) {
			final String oid = oids.get(t);
			final List<TransformSpec> list = new ArrayList<>();
			list.add(TransformSpec.leaf(null, Collections.singletonList(TransformSpec.LENS_LABEL),
				TilePlacementSpec.MPICBG_LENS, lensData));
			final double[] m = oid != null && placed.contains(oid) ? placements.get(oid) : null;
			if (m != null) list.add(TransformSpec.leaf(null, null, TilePlacementSpec.AFFINE, m[0] + " " + m[1] + " " +
				m[2] + " " + m[3] + " " + m[4] + " " + m[5]));
			else {
				final TransformSpec kept = TilePlacementSpec.withoutLensCorrection(t.transforms, in.render.shared(), file,
					"tile " + t.tileId);
				final TransformSpec rest = kept == null ? t.transforms : kept;
				if (rest.isList()) list.addAll(rest.children());
				else list.add(rest);
			}
			out.add(t.toJson(null, TransformSpec.list(list)));
		}
		return in.render.toJson(out);
	}
}
