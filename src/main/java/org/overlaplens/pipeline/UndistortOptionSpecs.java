package org.overlaplens.pipeline;

import java.nio.file.Paths;
import java.util.Arrays;
import java.util.Locale;

import org.overlaplens.OverlapLensException;
import org.overlaplens.resample.StripResampler;
import org.overlaplens.util.OptionSet;
import org.overlaplens.util.OptionSpec;
import org.overlaplens.util.OptionSpec.Kind;

/**
 * Every option of {@code undistort} ({@link UndistortPipeline.Options}), declared once: the command line is made
 * from {@link #SET}, and {@link UndistortPipeline.Options#validate()} checks its bounds.
 */
public final class UndistortOptionSpecs {

	private UndistortOptionSpecs() {}

	public static final OptionSpec<UndistortPipeline.Options> INPUT = OptionSpec.<UndistortPipeline.Options> of(
		"input", Kind.TEXT, o -> o.input, (o, v) -> o.input = Paths.get(v.toString())).positional(0).required().label(
			"PROJECT-or-SPECS").group(EstimateOptionSpecs.INPUT).help("A TrakEM2 project (.xml, .xml.gz) or render tile " +
				"specs (.json); not modified.");

	public static final OptionSpec<UndistortPipeline.Options> MODEL = OptionSpec.<UndistortPipeline.Options> of(
		"--model", Kind.TEXT, o -> o.model, (o, v) -> o.model = Paths.get(v.toString())).required().label("RESULT.json")
		.group(EstimateOptionSpecs.INPUT).help("result.json of estimate or fit (its \"model\").");

	public static final OptionSpec<UndistortPipeline.Options> OUT = OptionSpec.<UndistortPipeline.Options> of("--out",
		Kind.TEXT, o -> o.out, (o, v) -> o.out = Paths.get(v.toString())).required().label("DIR").group(
			EstimateOptionSpecs.INPUT).help("Folder for the corrected tiles and the project or specs.");

	public static final OptionSpec<UndistortPipeline.Options> INTERPOLATION = OptionSpec
		.<UndistortPipeline.Options> of("--interpolation", Kind.WORD, o -> o.interpolation.name().toLowerCase(
			Locale.ROOT), (o, v) -> o.interpolation = interpolation(v.toString())).label("bilinear|bicubic").words(Arrays
				.asList("bilinear", "bicubic")).group(EstimateOptionSpecs.INPUT).help("Resampling of the raw tile.");

	public static final OptionSpec<UndistortPipeline.Options> THREADS = EstimateOptionSpecs
		.<UndistortPipeline.Options> threads(o -> o.threads, (o, n) -> o.threads = n, "Threads of the resampling",
			"Threads of the resampling; the output does not depend on it.").range(1, false, EstimateOptions.MAX_THREADS);

	public static final OptionSpec<UndistortPipeline.Options> FORCE = OptionSpec.<UndistortPipeline.Options> of(
		"--force", Kind.FLAG, o -> o.force, (o, v) -> o.force = (Boolean) v).group(EstimateOptionSpecs.INPUT).help(
			"Replace corrected tiles or the project/specs that exist already in DIR (never an input).");

	public static final OptionSpec<UndistortPipeline.Options> ALLOW_DIFFERING_LAYERS = OptionSpec
		.<UndistortPipeline.Options> of("--allow-differing-layers", Kind.FLAG, o -> o.allowDifferingLayers, (o,
			v) -> o.allowDifferingLayers = (Boolean) v).group(EstimateOptionSpecs.INPUT).help("RESULT.json is a pooled " +
				"result whose \"layers_differing\" names layers of the input: put the pooled model on them anyway " +
				"(refused otherwise; use the layer's own layer-Z/result.json).");

	/** undistort's options in the order of --help's usage line. */
	public static final OptionSet<UndistortPipeline.Options> SET = OptionSet.of(UndistortPipeline.Options::new, Arrays
		.asList(INPUT, MODEL, OUT, INTERPOLATION, THREADS, FORCE, ALLOW_DIFFERING_LAYERS));

	/** {@code --interpolation}'s word, in any case. */
	static StripResampler.Interpolation interpolation(final String word) {
		switch (word.toLowerCase(Locale.ROOT)) {
			case "bilinear": return StripResampler.Interpolation.BILINEAR;
			case "bicubic": return StripResampler.Interpolation.BICUBIC;
			default: throw OverlapLensException.badOption("--interpolation must be bilinear or bicubic, is '" + word + "'");
		}
	}
}
