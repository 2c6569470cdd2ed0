package org.overlaplens.pipeline;

import java.nio.file.Path;
import java.util.List;

import org.overlaplens.OverlapLensException;
import org.overlaplens.util.AtomicFiles;
import org.overlaplens.image.ImageRegions;
import org.overlaplens.sift.Feature;
import org.overlaplens.io.FeaturesCsv;
import org.overlaplens.sift.PixelSource;
import org.overlaplens.sift.Region;
import org.overlaplens.sift.Sift;
import org.overlaplens.sift.SiftParameters;

/** The {@code features} command: SIFT features of one image (slice), optionally inside a rectangle, to CSV. */
public final class FeaturesPipeline {

	private FeaturesPipeline() {}

	/** Features of slice {@code slice} (1-based) inside roi (null: whole image), in image pixels. */
	public static List<Feature> extract(final Path image, final int slice, final Region roi,
		final SiftParameters params, final int threads)
	{
		final PixelSource src = ImageRegions.open(image, slice);
		if (roi != null && !roi.insideImage(src.width(), src.height()))
			throw OverlapLensException.inFile(image, "region " + roi + " (x,y,w,h) is not inside the " + src.width() +
				" x " + src.height() + " image");
		try {
			return Sift.extract(src, roi, params, threads);
		}
		catch (final IllegalArgumentException e) {
			throw OverlapLensException.inFile(image, e.getMessage());
		}
	}

	/** Extracts and writes FEATURES.csv; returns the number of features written. */
	public static int run(final Path image, final int slice, final Region roi, final SiftParameters params,
		final int threads, final Path out)
	{
		return run(image, slice, roi, params, threads, out, false);
	}

	/** @param force replace an existing FEATURES.csv (never the image) */
	public static int run(final Path image, final int slice, final Region roi, final SiftParameters params,
		final int threads, final Path out, final boolean force)
	{
		AtomicFiles.refuseInput(image, out, "input image");
		AtomicFiles.refuseExisting(out, force);
		final List<Feature> features = extract(image, slice, roi, params, threads);
		AtomicFiles.write(out, FeaturesCsv.encode(features));
		return features.size();
	}
}
