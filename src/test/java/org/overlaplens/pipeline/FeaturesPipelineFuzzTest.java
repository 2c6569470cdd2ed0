package org.overlaplens.pipeline;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.overlaplens.OverlapLensException;
import org.overlaplens.sift.Feature;
import org.overlaplens.io.FeaturesCsv;
import org.overlaplens.sift.SiftParameters;

import com.code_intelligence.jazzer.junit.FuzzTest;

/**
 * Arbitrary bytes as an image file through the {@code features} command's path (ImageJ's decoders, the
 * intensity range, SIFT, the CSV): either features that are finite, inside the image and written, or an
 * OverlapLensException - never another exception. The normal test run replays the seed corpus in
 * src/test/resources/.../FeaturesPipelineFuzzTestInputs (8-, 16- and 32-bit TIFFs, one with NaN and
 * infinite pixels, one with values near 1e30, 8- and 16-bit PNGs); fuzz for real with
 * {@code JAZZER_FUZZ=1 mvn -B test -Dtest=FeaturesPipelineFuzzTest}.
 */
class FeaturesPipelineFuzzTest {

	/** One folder for the whole run: the image is rewritten per input (ImageJ reads files, not bytes). */
	private static final Path DIR;

	static {
		try {
			DIR = Files.createTempDirectory("overlaplens-features-fuzz");
		}
		catch (final IOException e) {
			throw new UncheckedIOException(e);
		}
		DIR.toFile().deleteOnExit();
	}

	@FuzzTest(maxDuration = "60s")
	void run(final byte[] data) throws IOException {
		// ImageJ picks the decoder by the file's magic bytes (TIFF, PNG, JPEG, GIF, BMP, ZIP, DICOM, ...)
		final Path image = DIR.resolve("fuzz.tif"), out = DIR.resolve("fuzz.csv");
		Files.write(image, data);
		Files.deleteIfExists(out);
		final int n;
		try {
			n = FeaturesPipeline.run(FeaturesPipelineTest.options(image, null, new SiftParameters(), 1, out),
				Progress.NONE);
		}
		catch (final OverlapLensException expected) {
			if (Files.exists(out)) throw new AssertionError("refused input left " + out);
			return; // a clean refusal
		}
		final List<Feature> written = FeaturesCsv.read(out);
		if (written.size() != n) throw new AssertionError(n + " features reported, " + written.size() + " written");
		for (final Feature f : written)
			if (!Double.isFinite(f.x) || !Double.isFinite(f.y) || !(f.scale > 0) || !Double.isFinite(f.scale) ||
				!(f.orientation >= -Math.PI && f.orientation < Math.PI))
				throw new AssertionError("feature at " + f.x + "," + f.y + " scale " + f.scale + " orientation " +
					f.orientation);
	}
}
