package org.overlaplens.pipeline;

import java.util.ArrayList;
import java.util.List;

import org.overlaplens.OverlapLensException;
import org.overlaplens.io.TilePixels;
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
final class TileFeatures {

	private TileFeatures() {}

	static List<Feature> extract(final TrakEM2Patch patch, final List<Rect> regions, final SiftParameters params,
		final int threads)
	{
		final PixelSource source = TilePixels.open(patch.imagePath, patch.sliceIndex < 0 ? 0 : patch.sliceIndex,
			patch.oWidth, patch.oHeight, patch.min, patch.max);
		try {
			final List<Feature> all = new ArrayList<>();
			final List<Region> done = new ArrayList<>();
			for (final Rect r : regions) {
				final int[] b = r.pixelBounds();
				if (b[2] <= 0 || b[3] <= 0) continue;
				final Region roi = new Region(b[0], b[1], b[2], b[3]);
				for (final Feature f : Sift.extract(source, roi, params, threads)) {
					boolean seen = false;
					for (final Region d : done)
						if (d.containsPoint(f.x, f.y)) {
							seen = true;
							break;
						}
					if (!seen) all.add(f);
				}
				done.add(roi);
			}
			all.sort(FeatureOrder.INSTANCE);
			return all;
		}
		catch (final IllegalArgumentException e) {
			throw OverlapLensException.inFile(patch.imagePath, "cannot extract features: " + e.getMessage());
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
