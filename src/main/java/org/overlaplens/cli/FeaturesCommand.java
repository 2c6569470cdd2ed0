package org.overlaplens.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;

import org.overlaplens.OverlapLensException;
import org.overlaplens.pipeline.FeaturesPipeline;
import org.overlaplens.sift.FeatureSource;
import org.overlaplens.sift.Region;
import org.overlaplens.sift.SiftParameters;
import org.overlaplens.util.Choices;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

@Command(name = "features", mixinStandardHelpOptions = true,
	description = "Extracts SIFT features from one image (optionally inside a rectangle) into a CSV file " +
		"(header x,y,scale,orientation,d0..d127; coordinates in the image's pixels, descriptors in OpenCV units).")
public final class FeaturesCommand implements Callable<Integer> {

	private static final SiftParameters DEFAULTS = new SiftParameters();

	@Mixin
	CommonOptions common;

	@Spec
	CommandSpec spec;

	@Parameters(index = "0", paramLabel = "IMAGE", description = "8-, 16- or 32-bit grey image (TIFF or anything ImageJ opens).")
	Path image;

	@Option(names = "--out", required = true, paramLabel = "FEATURES.csv", description = "Output CSV.")
	Path out;

	@Option(names = "--force", description = "Replace FEATURES.csv if it exists (never the image).")
	boolean force;

	@Option(names = "--roi", paramLabel = "X,Y,W,H", description = "Only features inside this rectangle (pixels).")
	String roi;

	@Option(names = "--slice", defaultValue = "1", description = "Stack slice, 1-based (default ${DEFAULT-VALUE}).")
	int slice;

	@Option(names = "--threads", paramLabel = "N", description = "Worker threads; 0 or absent: all cores.")
	Integer threads;

	@Option(names = "--upright", negatable = true, defaultValue = "" + SiftParameters.UPRIGHT, fallbackValue = "true",
		description = "All orientations 0 (tiles of one camera share orientation; default on). --no-upright " +
			"assigns Lowe's dominant orientations.")
	boolean upright;

	@Option(names = "--upsample", description = "Double the image first (more, finer features; slower).")
	boolean upsample = DEFAULTS.upsample;

	@Option(names = "--contrast-threshold",
		description = "OpenCV-style contrast threshold on [0,1] intensities (default ${DEFAULT-VALUE}).")
	double contrastThreshold = DEFAULTS.contrastThreshold;

	@Option(names = "--features", paramLabel = "F", description = "overlaplens|mpicbg: whose SIFT (mpicbg: " +
		"FloatArray2DSIFT, where it is on the class path; its own thresholds and orientations; default " +
		"${DEFAULT-VALUE}).")
	String features = DEFAULTS.features.toString();

	@Override
	public Integer call() {
		final SiftParameters p = new SiftParameters();
		p.upright = upright;
		p.upsample = upsample;
		p.contrastThreshold = contrastThreshold;
		p.features = Choices.parse("--features", features, FeatureSource.values());
		final int n = CommonOptions.threads(threads);
		final int count = FeaturesPipeline.run(image, slice, roi == null ? null : parseRoi(roi), p, n, out, force);
		spec.commandLine().getOut().println(count + " features -> " + out);
		return 0;
	}

	static Region parseRoi(final String s) {
		final String[] f = s.split(",");
		if (f.length != 4) throw OverlapLensException.badOption("--roi must be X,Y,W,H, got '" + s + "'");
		try {
			final int x = Integer.parseInt(f[0].trim()), y = Integer.parseInt(f[1].trim());
			final int w = Integer.parseInt(f[2].trim()), h = Integer.parseInt(f[3].trim());
			if (w <= 0 || h <= 0) throw OverlapLensException.badOption("--roi width and height must be positive, got '" + s + "'");
			return new Region(x, y, w, h);
		}
		catch (final NumberFormatException e) {
			throw OverlapLensException.badOption("--roi must be four integers X,Y,W,H, got '" + s + "'");
		}
	}
}
