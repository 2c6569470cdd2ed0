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
import org.overlaplens.util.Cancellation;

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

	/** features' options ({@link FeaturesOptionSpecs#SET} declares each once). */
	public static final class Options {
		/** The grey image (never modified). */
		public Path image;
		/** FEATURES.csv. */
		public Path out;
		/** Replace an existing FEATURES.csv (never the image). */
		public boolean force;
		/** Only features inside this rectangle; null: the whole image. */
		public Region roi;
		/** Stack slice, 1-based. */
		public int slice = 1;
		public int threads = Runtime.getRuntime().availableProcessors();
		public SiftParameters sift = new SiftParameters();

		/** Refuses options out of their bounds in one line naming the option. */
		public void validate() {
			FeaturesOptionSpecs.SET.checkRequired(this);
			if (sift == null) throw new OverlapLensException("features needs SIFT parameters");
			FeaturesOptionSpecs.SET.check(this);
		}
	}

	/**
	 * Extracts and writes FEATURES.csv; returns the number of features written.
	 *
	 * @param progress its stop request ({@link Progress#cancelled()}) stops SIFT between chunks
	 */
	public static int run(final Options options, final Progress progress) {
		options.validate();
		AtomicFiles.refuseInput(options.image, options.out, "input image");
		AtomicFiles.refuseExisting(options.out, options.force);
		final List<Feature> features = Cancellation.during(progress::cancelled, () -> extract(options.image,
			options.slice, options.roi, options.sift, options.threads));
		AtomicFiles.write(options.out, FeaturesCsv.encode(features));
		return features.size();
	}
}
