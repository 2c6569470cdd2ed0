package org.overlaplens.pipeline;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.overlaplens.OverlapLensException;
import org.overlaplens.match.TileGeometry;
import org.overlaplens.trakem2.TrakEM2Layer;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2Project;
import org.overlaplens.util.NumberText;

/**
 * The layer and the patches an estimate works on ({@code --layer}, {@code --tiles}); the first is fixed.
 * {@code --tiles} names patches by index in the layer's document order, by {@code oid:N}, or by image file
 * name or title; {@link #listing} prints them all ({@code estimate --list-tiles}).
 */
public final class TileSelection {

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
		return choose(project, z, tiles, null, file);
	}

	/**
	 * @param tiles patch indices (null: all, unless {@code names})
	 * @param names {@code --tiles} as written, when it names patches other than by index: each an index, an
	 *          {@code oid:N} or an image file name or title (null: {@code tiles})
	 */
	static TileSelection choose(final TrakEM2Project project, final Double z, final int[] tiles,
		final List<String> names, final Path file)
	{
		final TrakEM2Layer layer = layerOf(project, z, file);
		final List<TrakEM2Patch> all = layer.patches();
		if (all.isEmpty()) throw OverlapLensException.inFile(file, "layer z=" + zText(layer.z) +
			" has no patches");
		final int[] idx;
		if (names != null) idx = resolve(names, layer, file);
		else if (tiles == null) {
			idx = new int[all.size()];
			for (int i = 0; i < idx.length; i++) idx[i] = i;
		}
		else idx = tiles.clone();
		final Set<Integer> seen = new HashSet<>();
		final List<TrakEM2Patch> chosen = new ArrayList<>();
		for (final int i : idx) {
			if (i < 0 || i >= all.size()) throw OverlapLensException.inFile(file, "--tiles index " + i +
				" is out of range: layer z=" + zText(layer.z) + " has " + all.size() + " patches (0.." +
				(all.size() - 1) + ")" + oidHint(all, i));
			if (!seen.add(i)) throw OverlapLensException.badOption("--tiles lists index " + i + (names == null ? ""
				: " (patch " + all.get(i).oid + ")") + " twice");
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

	/** The layer estimate works on: the one at z, else the first with two or more patches. */
	static TrakEM2Layer layerOf(final TrakEM2Project project, final Double z, final Path file) {
		if (project.layers().isEmpty()) throw OverlapLensException.inFile(file, "the project has no layers");
		if (z != null) return layerAt(project.layers(), z, file);
		for (final TrakEM2Layer l : project.layers())
			if (l.patches().size() >= 2) return l;
		throw OverlapLensException.inFile(file, project.patches().isEmpty()
			? "the project has no patches" : "no layer has two or more patches, so there are no overlaps to measure");
	}

	/** Prefix of a {@code --tiles} entry that names a patch by its oid. */
	static final String OID = "oid:";

	/**
	 * Each {@code --tiles} entry as a patch index of the layer: a plain number is an index (as always), {@code oid:N}
	 * the patch with that oid, anything else the one patch whose image file name (or full path as the project
	 * writes it, or title) it is.
	 */
	static int[] resolve(final List<String> names, final TrakEM2Layer layer, final Path file) {
		final List<TrakEM2Patch> all = layer.patches();
		final int[] idx = new int[names.size()];
		for (int k = 0; k < idx.length; k++) {
			final String n = names.get(k).trim();
			if (n.matches("-?[0-9]+")) {
				try {
					idx[k] = Integer.parseInt(n);
				}
				catch (final NumberFormatException e) {
					idx[k] = Integer.MAX_VALUE; // refused as out of range
				}
				continue;
			}
			final List<Integer> hits = new ArrayList<>();
			final boolean byOid = n.startsWith(OID);
			final String want = byOid ? n.substring(OID.length()).trim() : n;
			for (int i = 0; i < all.size(); i++) {
				final TrakEM2Patch p = all.get(i);
				if (byOid ? p.oid.equals(want) : want.equals(p.imagePath.getFileName().toString()) || want.equals(p
					.imagePath.toString()) || want.equals(p.title)) hits.add(i);
			}
			if (hits.isEmpty()) throw OverlapLensException.inFile(file, "--tiles '" + n + "' names no patch of layer z=" +
				zText(layer.z) + (byOid ? " (no such oid)" : " (by image file name or title)") + "; estimate " +
				"--list-tiles lists them");
			if (hits.size() > 1) {
				final List<String> oids = new ArrayList<>();
				for (final int i : hits) oids.add(all.get(i).oid);
				throw OverlapLensException.inFile(file, "--tiles '" + n + "' names " + hits.size() + " patches of layer z=" +
					zText(layer.z) + " (oids " + String.join(", ", oids) + "); name one by oid:N or index");
			}
			idx[k] = hits.get(0);
		}
		return idx;
	}

	/** For an index out of range that is some patch's oid: how to say that. */
	private static String oidHint(final List<TrakEM2Patch> all, final int i) {
		for (final TrakEM2Patch p : all)
			if (p.oid.equals(Integer.toString(i))) return "; patch oid " + i + " is " + OID + i;
		return "";
	}

	/**
	 * {@code estimate --list-tiles}: the layer estimate would work on (see {@link #layerOf}) and each of its
	 * patches with the index, oid, image file, world position of its pixel (0, 0), size and title, then the
	 * 2x2 block whose 4-way overlap Figure 1 and Table 2 would use. Reads the project only.
	 */
	public static List<String> listing(final Path projectFile, final Double z) {
		final TrakEM2Project project = MontageInput.read(projectFile).project;
		final TrakEM2Layer layer = layerOf(project, z, projectFile);
		final List<TrakEM2Patch> all = layer.patches();
		final List<String> others = new ArrayList<>();
		for (final TrakEM2Layer l : project.layers()) if (l != layer) others.add(zText(l.z));
		final List<String> out = new ArrayList<>();
		out.add(projectFile.getFileName() + ": layer z=" + zText(layer.z) + ", " + all.size() + " patches" + (others
			.isEmpty() ? "" : " (other layers: z=" + String.join(", ", others.size() > 12 ? others.subList(0, 12)
				: others) + (others.size() > 12 ? ", ..." : "") + "; choose with --layer)"));
		final List<String[]> rows = new ArrayList<>();
		rows.add(new String[] { "index", "oid", "file", "x", "y", "width", "height", "title" });
		final List<TileGeometry> geometry = new ArrayList<>();
		for (int i = 0; i < all.size(); i++) {
			final TrakEM2Patch p = all.get(i);
			final TileGeometry g = new TileGeometry(p.oid, p.oWidth, p.oHeight, p.affine());
			geometry.add(g);
			rows.add(new String[] { Integer.toString(i), p.oid, p.imagePath.getFileName() + (p.sliceIndex > 0 ? " slice " +
				p.sliceIndex : ""), NumberText.integerOrShortest(g.offsetX()), NumberText.integerOrShortest(g.offsetY()),
				Integer.toString(p.oWidth), Integer.toString(p.oHeight), p.title });
		}
		final int[] widths = new int[rows.get(0).length];
		for (final String[] r : rows) for (int c = 0; c < r.length; c++) widths[c] = Math.max(widths[c], r[c].length());
		for (final String[] r : rows) {
			final StringBuilder sb = new StringBuilder();
			for (int c = 0; c < r.length; c++) {
				if (c > 0) sb.append("  ");
				sb.append(c == r.length - 1 ? r[c] : String.format(java.util.Locale.ROOT, "%-" + widths[c] + "s", r[c]));
			}
			out.add(sb.toString());
		}
		final int[] block = all.size() < 4 ? null : FourWayOverlapAnalysis.centralBlock(geometry);
		if (block == null) out.add("no four patches share a 4-way overlap: Figure 1 and Table 2 need a 2x2 block");
		else {
			final List<String> oids = new ArrayList<>();
			for (final int i : block) oids.add(all.get(i).oid);
			out.add("Figure 1 and Table 2 would use indices " + block[0] + "," + block[1] + "," + block[2] + "," + block[3] +
				" (oids " + String.join(", ", oids) + "): the 4-way overlap nearest the montage centre");
		}
		return out;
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

	/** This selection without the patches at the given positions (of {@link #patches}). */
	TileSelection without(final java.util.Set<Integer> positions) {
		final List<TrakEM2Patch> kept = new java.util.ArrayList<>();
		final int[] idx = new int[patches.size() - positions.size()];
		for (int i = 0, k = 0; i < patches.size(); i++) if (!positions.contains(i)) {
			kept.add(patches.get(i));
			idx[k++] = indices[i];
		}
		return new TileSelection(layer, kept, idx);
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
