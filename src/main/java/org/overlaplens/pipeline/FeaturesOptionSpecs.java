package org.overlaplens.pipeline;

import java.nio.file.Paths;
import java.util.Arrays;

import org.overlaplens.OverlapLensException;
import org.overlaplens.sift.Region;
import org.overlaplens.sift.SiftOptionSpecs;
import org.overlaplens.util.OptionSet;
import org.overlaplens.util.OptionSpec;
import org.overlaplens.util.OptionSpec.Kind;

/**
 * Every option of {@code features} ({@link FeaturesPipeline.Options}), declared once: the command line is made
 * from {@link #SET}, and {@link FeaturesPipeline.Options#validate()} checks its bounds. SIFT's options are
 * estimate's ({@link SiftOptionSpecs}), plus {@code --upright}.
 */
public final class FeaturesOptionSpecs {

	private FeaturesOptionSpecs() {}

	public static final OptionSpec<FeaturesPipeline.Options> IMAGE = OptionSpec.<FeaturesPipeline.Options> of("image",
		Kind.TEXT, o -> o.image, (o, v) -> o.image = Paths.get(v.toString())).positional(0).required().label("IMAGE")
		.group(EstimateOptionSpecs.INPUT).help("8-, 16- or 32-bit grey image (TIFF or anything ImageJ opens).");

	public static final OptionSpec<FeaturesPipeline.Options> OUT = OptionSpec.<FeaturesPipeline.Options> of("--out",
		Kind.TEXT, o -> o.out, (o, v) -> o.out = Paths.get(v.toString())).required().label("FEATURES.csv").group(
			EstimateOptionSpecs.INPUT).help("Output CSV.");

	public static final OptionSpec<FeaturesPipeline.Options> FORCE = OptionSpec.<FeaturesPipeline.Options> of(
		"--force", Kind.FLAG, o -> o.force, (o, v) -> o.force = (Boolean) v).group(EstimateOptionSpecs.INPUT).help(
			"Replace FEATURES.csv if it exists (never the image).");

	public static final OptionSpec<FeaturesPipeline.Options> ROI = OptionSpec.<FeaturesPipeline.Options> of("--roi",
		Kind.TEXT, o -> o.roi, (o, v) -> o.roi = roi(v.toString())).label("X,Y,W,H").group(EstimateOptionSpecs.INPUT)
		.help("Only features inside this rectangle (pixels).");

	public static final OptionSpec<FeaturesPipeline.Options> SLICE = OptionSpec.<FeaturesPipeline.Options> of(
		"--slice", Kind.INTEGER, o -> o.slice, (o, v) -> o.slice = (Integer) v).label("N").group(
			EstimateOptionSpecs.INPUT).help("Stack slice, 1-based.");

	public static final OptionSpec<FeaturesPipeline.Options> THREADS = EstimateOptionSpecs
		.<FeaturesPipeline.Options> threads(o -> o.threads, (o, n) -> o.threads = n, "Worker threads of SIFT",
			"Worker threads of SIFT; the features do not depend on it.").range(1, false, EstimateOptions.MAX_THREADS);

	/** features' options in the order of --help's usage line. */
	public static final OptionSet<FeaturesPipeline.Options> SET = OptionSet.of(FeaturesPipeline.Options::new, Arrays
		.asList(IMAGE, OUT, FORCE, ROI, SLICE, THREADS), Arrays.asList(SiftOptionSpecs.UPRIGHT.on(o -> o.sift),
			SiftOptionSpecs.UPSAMPLE.on(o -> o.sift), SiftOptionSpecs.CONTRAST_THRESHOLD.on(o -> o.sift),
			SiftOptionSpecs.FEATURES.on(o -> o.sift)));

	/** {@code --roi X,Y,W,H}: four integers, a positive width and height. */
	static Region roi(final String s) {
		final String[] f = s.split(",");
		if (f.length != 4) throw OverlapLensException.badOption("--roi must be X,Y,W,H, got '" + s + "'");
		try {
			final int x = Integer.parseInt(f[0].trim()), y = Integer.parseInt(f[1].trim());
			final int w = Integer.parseInt(f[2].trim()), h = Integer.parseInt(f[3].trim());
			if (w <= 0 || h <= 0) throw OverlapLensException.badOption("--roi width and height must be positive, got '" + s +
				"'");
			return new Region(x, y, w, h);
		}
		catch (final NumberFormatException e) {
			throw OverlapLensException.badOption("--roi must be four integers X,Y,W,H, got '" + s + "'");
		}
	}
}
