package org.overlaplens.pipeline;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.overlaplens.OverlapLensException;
import org.overlaplens.trakem2.TrakEM2Layer;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2Project;
import org.overlaplens.util.NumberText;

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
		if (z != null) layer = layerAt(project.layers(), z, file);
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
		if (all.isEmpty()) throw OverlapLensException.inFile(file, "layer z=" + zText(layer.z) +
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
				" is out of range: layer z=" + zText(layer.z) + " has " + all.size() + " patches (0.." +
				(all.size() - 1) + ")");
			if (!seen.add(i)) throw OverlapLensException.badOption("--tiles lists index " + i + " twice");
			chosen.add(all.get(i));
		}
		if (chosen.size() < 2) throw OverlapLensException.badOption("--tiles needs at least two tiles that overlap");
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

	/**
	 * Two chosen patches that show one image (file and slice; also through another spelling or a link)
	 * would match each other perfectly and tell nothing about the lens: named, not fitted.
	 */
	void refuseSharedImages(final Path project) {
		final Map<String, TrakEM2Patch> seen = new LinkedHashMap<>();
		for (final TrakEM2Patch p : patches) {
			Path real;
			try {
				real = p.imagePath.toRealPath();
			}
			catch (final java.io.IOException | SecurityException e) {
				real = p.imagePath.toAbsolutePath().normalize(); // missing: reported when it is read
			}
			final TrakEM2Patch first = seen.putIfAbsent(real + "#" + p.sliceIndex, p);
			if (first != null) throw OverlapLensException.inFile(project, "patches " + first.oid + " (" + first.title +
				") and " + p.oid + " (" + p.title + ") show the same image " + p.imagePath.getFileName() + (p.sliceIndex
					> 0 ? " slice " + p.sliceIndex : "") + ": their overlap would match itself and say nothing about the " +
				"lens; remove one of them or choose tiles with --tiles");
		}
	}

	String describe() {
		final StringBuilder sb = new StringBuilder("indices ");
		for (int i = 0; i < indices.length; i++) sb.append(i == 0 ? "" : ",").append(indices[i]);
		return sb.toString();
	}

	/**
	 * The layer at z: the one whose z equals it, else the nearest within 1e-6 relative (a z written as
	 * 0.30000000000000004 by TrakEM2's arithmetic is still {@code --layer 0.3}); two layers that close make
	 * the choice ambiguous, and it is refused.
	 */
	static TrakEM2Layer layerAt(final List<TrakEM2Layer> layers, final double z, final Path file) {
		final double tol = 1e-6 * Math.max(1, Math.abs(z));
		final List<TrakEM2Layer> near = new ArrayList<>();
		for (final TrakEM2Layer l : layers) {
			if (l.z == z) return l;
			if (Math.abs(l.z - z) <= tol) near.add(l);
		}
		final List<String> zs = new ArrayList<>();
		for (final TrakEM2Layer l : near.size() > 1 ? near : layers) zs.add(zText(l.z));
		if (near.size() > 1) throw OverlapLensException.inFile(file, "--layer " + zText(z) + " is ambiguous: layers at z=" +
			String.join(", ", zs) + " are all that close; give the z exactly");
		if (near.isEmpty()) throw OverlapLensException.inFile(file, "no layer with z=" + zText(z) + " (layers: z=" +
			String.join(", ", zs) + ")");
		return near.get(0);
	}

	/** A z with every digit that tells it from its neighbours (Java's shortest round-trip form). */
	static String zText(final double z) {
		return NumberText.integerOrShortest(z);
	}
}
