package org.overlaplens.pipeline;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

import org.overlaplens.OverlapLensException;
import org.overlaplens.trakem2.TrakEM2Layer;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2Project;

/** The layer and the patches an estimate works on ({@code --layer}, {@code --tiles}); the first is fixed. */
final class TileSelection {

	final TrakEM2Layer layer;
	final List<TrakEM2Patch> patches;
	/** Index of each chosen patch in the layer's document order. */
	final int[] indices;

	private TileSelection(final TrakEM2Layer layer, final List<TrakEM2Patch> patches, final int[] indices) {
		this.layer = layer;
		this.patches = patches;
		this.indices = indices;
	}

	static TileSelection choose(final TrakEM2Project project, final Double z, final int[] tiles, final Path file) {
		if (project.layers().isEmpty()) throw OverlapLensException.inFile(file, "the project has no layers");
		TrakEM2Layer layer = null;
		if (z != null) {
			for (final TrakEM2Layer l : project.layers())
				if (l.z == z) {
					layer = l;
					break;
				}
			if (layer == null) {
				final List<String> zs = new ArrayList<>();
				for (final TrakEM2Layer l : project.layers()) zs.add(EstimatePipeline.fmt(l.z));
				throw OverlapLensException.inFile(file, "no layer with z=" + EstimatePipeline.fmt(z) + " (layers: z=" +
					String.join(", ", zs) + ")");
			}
		}
		else {
			for (final TrakEM2Layer l : project.layers())
				if (l.patches().size() >= 2) {
					layer = l;
					break;
				}
			if (layer == null) throw OverlapLensException.inFile(file, project.patches().isEmpty()
				? "the project has no patches" : "no layer has two or more patches, so there are no overlaps to measure");
		}
		final List<TrakEM2Patch> all = layer.patches();
		if (all.isEmpty()) throw OverlapLensException.inFile(file, "layer z=" + EstimatePipeline.fmt(layer.z) +
			" has no patches");
		final int[] idx;
		if (tiles == null) {
			idx = new int[all.size()];
			for (int i = 0; i < idx.length; i++) idx[i] = i;
		}
		else idx = tiles.clone();
		final Set<Integer> seen = new HashSet<>();
		final List<TrakEM2Patch> chosen = new ArrayList<>();
		for (final int i : idx) {
			if (i < 0 || i >= all.size()) throw OverlapLensException.inFile(file, "--tiles index " + i +
				" is out of range: layer z=" + EstimatePipeline.fmt(layer.z) + " has " + all.size() + " patches (0.." +
				(all.size() - 1) + ")");
			if (!seen.add(i)) throw new OverlapLensException("--tiles lists index " + i + " twice");
			chosen.add(all.get(i));
		}
		if (chosen.size() < 2) throw new OverlapLensException("--tiles needs at least two tiles that overlap");
		final TrakEM2Patch first = chosen.get(0);
		for (final TrakEM2Patch p : chosen) {
			if (p.oWidth != first.oWidth || p.oHeight != first.oHeight) throw OverlapLensException.inFile(file,
				"patch " + p.oid + " (" + p.title + ") is " + p.oWidth + " x " + p.oHeight + " px but patch " + first.oid +
					" is " + first.oWidth + " x " + first.oHeight + "; one camera, one tile size: choose tiles with --tiles");
			if (p.hasCoordinateTransform()) throw OverlapLensException.inFile(file, "patch " + p.oid + " (" + p.title +
				") already has a coordinate transform; estimate the lens distortion on the uncorrected project");
		}
		return new TileSelection(layer, chosen, idx);
	}

	String describe() {
		final StringBuilder sb = new StringBuilder("indices ");
		for (int i = 0; i < indices.length; i++) sb.append(i == 0 ? "" : ",").append(indices[i]);
		return sb.toString();
	}
}
