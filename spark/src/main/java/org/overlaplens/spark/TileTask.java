package org.overlaplens.spark;

import java.io.Serializable;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.List;

import org.overlaplens.OverlapLensException;
import org.overlaplens.match.Rect;
import org.overlaplens.pipeline.Checksums;
import org.overlaplens.pipeline.TileFeatures;
import org.overlaplens.sift.Feature;
import org.overlaplens.sift.SiftParameters;
import org.overlaplens.trakem2.TrakEM2Patch;

/**
 * What an executor needs to find one tile's features: the image's path as written in the project (so every
 * executor must see the images under the same path, e.g. a shared file system), its slice, size, display
 * range, and the overlap rectangles to search.
 */
final class TileTask implements Serializable {

	private static final long serialVersionUID = 1L;

	/** What an executor adds when the image is not there at all (the driver's {@link ImageSeenNowhere} looks for it). */
	static final String NOT_SEEN = "every executor must see the project's images under the paths the project names";

	final int tile;
	final String image;
	final int slice, width, height;
	final double min, max;
	/** x0, y0, x1, y1 per rectangle. */
	final double[][] regions;

	TileTask(final int tile, final TrakEM2Patch p, final List<Rect> regions) {
		this.tile = tile;
		image = p.imagePath.toString();
		slice = p.sliceIndex;
		width = p.oWidth;
		height = p.oHeight;
		min = p.min;
		max = p.max;
		this.regions = new double[regions.size()][];
		for (int i = 0; i < regions.size(); i++) {
			final Rect r = regions.get(i);
			this.regions[i] = new double[] { r.x0, r.y0, r.x1, r.y1 };
		}
	}

	/**
	 * The same SIFT call as the single-machine estimate (results do not depend on {@code threads}), and the
	 * image's SHA-256 while it is at hand. A bad or missing image names the executor and its host.
	 */
	FeatureBlock extract(final SiftParameters sift, final int threads) {
		final List<Rect> rects = new ArrayList<>();
		for (final double[] r : regions) rects.add(new Rect(r[0], r[1], r[2], r[3]));
		final Path file = Paths.get(image);
		try {
			final List<Feature> f = TileFeatures.extract(file, slice, width, height, min, max, rects, sift, threads);
			return new FeatureBlock(tile, f, Checksums.sha256(file));
		}
		catch (final OverlapLensException e) {
			throw new OverlapLensException(e.kind(), e.getMessage() + " (" + SparkCluster.thisExecutor() + (Files
				.isRegularFile(file) ? "" : "; " + NOT_SEEN + ", e.g. on a shared file system") + ")", e);
		}
	}
}
