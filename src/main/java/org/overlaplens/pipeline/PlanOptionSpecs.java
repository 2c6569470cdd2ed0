package org.overlaplens.pipeline;

import java.util.Arrays;

import org.overlaplens.util.OptionSet;
import org.overlaplens.util.OptionSpec;
import org.overlaplens.util.OptionSpec.Kind;

/** Every option of {@code plan} ({@link AcquisitionPlan.Options}), declared once; the fit's are estimate's. */
public final class PlanOptionSpecs {

	private PlanOptionSpecs() {}

	public static final OptionSpec<AcquisitionPlan.Options> K = OptionSpec.<AcquisitionPlan.Options> of("--k",
		Kind.NUMBER, o -> Double.isNaN(o.k) ? null : o.k, (o, v) -> o.k = (Double) v).label("K").group(
			EstimateOptionSpecs.INPUT).defaultText("synth's, the report's relative distortion for the tile width").help(
				"Division model K in px^-2.");

	public static final OptionSpec<AcquisitionPlan.Options> LENS = OptionSpec.<AcquisitionPlan.Options> of("--lens",
		Kind.TEXT, o -> o.lens == null ? null : o.lens.source, (o, v) -> o.lens = PriorFile.read(v.toString())).label(
			"FILE").group(EstimateOptionSpecs.INPUT).defaultText("the prior's, else the division model of --k").help(
				"The lens to synthesise the matches through, read as --prior reads a calibration; the fit uses --prior " +
				"only when given.");

	public static final OptionSpec<AcquisitionPlan.Options> DENSITY = OptionSpec.<AcquisitionPlan.Options> of(
		"--density", Kind.NUMBER, o -> o.density, (o, v) -> o.density = (Double) v).label("N").group(
			EstimateOptionSpecs.INPUT).range(0, true, 1e6).help("Matches per Mpx^2 of overlap (the default is synth's " +
				"EM texture at 640x540 px).");

	/** plan's options in the order of --help and the docs' table. */
	public static final OptionSet<AcquisitionPlan.Options> SET = OptionSet.of(AcquisitionPlan.Options::new, Arrays
		.asList(FitPipelineOptionSpecs.tileSize(o -> new int[] { o.width, o.height }, (o, wh) -> {
			o.width = wh[0];
			o.height = wh[1];
		}), K, LENS, DENSITY), OptionSpec.on(EstimateOptionSpecs.FIT_WITH_PRIOR, o -> o.fit));
}
