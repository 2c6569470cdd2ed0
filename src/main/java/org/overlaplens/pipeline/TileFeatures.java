package org.overlaplens.pipeline;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

import org.overlaplens.OverlapLensException;
import org.overlaplens.image.TilePixels;
import org.overlaplens.match.Rect;
import org.overlaplens.sift.Feature;
import org.overlaplens.sift.FeatureOrder;
import org.overlaplens.sift.PixelSource;
import org.overlaplens.sift.Region;
import org.overlaplens.sift.Sift;
import org.overlaplens.sift.SiftParameters;
import org.overlaplens.trakem2.TrakEM2Patch;

/**
 * SIFT features of one patch, extracted only in the union of its overlaps (plus a margin): each rectangle
 * once, and a feature found in two rectangles (the 4-way corner lies in both strips) kept once.
 */
public final class TileFeatures {

	private TileFeatures() {}

	/** Same keypoint: within 0.5 px, scale within 5%, same orientation. */
	private static boolean isKnown(final Feature f, final Map<Long, List<Feature>> seen) {
		final double cx = Math.floor(f.x / 2), cy = Math.floor(f.y / 2);
		for (int dy = -1; dy <= 1; dy++) for (int dx = -1; dx <= 1; dx++) {
			final List<Feature> c = seen.get(cell(cx + dx, cy + dy));
			if (c == null) continue;
			for (final Feature g : c)
				if (Math.abs(g.x - f.x) < 0.5 && Math.abs(g.y - f.y) < 0.5 && Math.abs(g.scale / f.scale - 1) < 0.05 &&
					Math.abs(g.orientation - f.orientation) < 1e-3) return true;
		}
		return false;
	}

	private static long cell(final double cx, final double cy) {
		return ((long) cx << 32) ^ ((long) cy & 0xffffffffL);
	}

	/**
	 * Opens the patch's image and closes it again: refuses, naming the file, an image that is missing or whose
	 * size is not the patch's o_width x o_height (before "the tiles do not overlap" is blamed on the placement).
	 */
	static void checkImage(final TrakEM2Patch patch) {
		final PixelSource source = TilePixels.open(patch.imagePath, patch.sliceIndex < 0 ? 0 : patch.sliceIndex,
			patch.oWidth, patch.oHeight, patch.min, patch.max);
		if (source instanceof AutoCloseable) try {
			((AutoCloseable) source).close();
		}
		catch (final Exception ignored) {
			// read-only image
		}
	}

	static List<Feature> extract(final TrakEM2Patch patch, final List<Rect> regions, final SiftParameters params,
		final int threads)
	{
		return extract(patch.imagePath, patch.sliceIndex, patch.oWidth, patch.oHeight, patch.min, patch.max, regions,
			params, threads);
	}

	/**
	 * The same from a patch's image fields (for a backend that ships only those to where the image is read):
	 * the image file, its stack slice (-1 = none), its size and display range.
	 */
	public static List<Feature> extract(final java.nio.file.Path imagePath, final int sliceIndex, final int width,
		final int height, final double min, final double max, final List<Rect> regions, final SiftParameters params,
		final int threads)
	{
		final PixelSource source = TilePixels.open(imagePath, sliceIndex < 0 ? 0 : sliceIndex, width, height, min,
			max);
		try {
			final List<Feature> all = new ArrayList<>();
			// features already kept, hashed by their 2 px cell, to recognise the same keypoint found again by a
			// later region (the 4-way corner lies in both strips); a point an earlier region missed is kept
			final Map<Long, List<Feature>> seen = new HashMap<>();
			for (final Rect r : regions) {
				final int[] b = r.pixelBounds();
				if (b[2] <= 0 || b[3] <= 0) continue;
				final List<Feature> found = Sift.extract(source, new Region(b[0], b[1], b[2], b[3]), params, threads);
				final List<Feature> fresh = new ArrayList<>();
				for (final Feature f : found) if (!isKnown(f, seen)) fresh.add(f);
				for (final Feature f : fresh) {
					seen.computeIfAbsent(cell(Math.floor(f.x / 2), Math.floor(f.y / 2)), k -> new ArrayList<>()).add(f);
					all.add(f);
				}
			}
			all.sort(FeatureOrder.INSTANCE);
			return all;
		}
		catch (final IllegalArgumentException e) {
			throw OverlapLensException.inFile(imagePath, "cannot extract features: " + e.getMessage());
		}
		finally {
			if (source instanceof AutoCloseable) try {
				((AutoCloseable) source).close();
			}
			catch (final Exception ignored) {
				// read-only image
			}
		}
	}
}
