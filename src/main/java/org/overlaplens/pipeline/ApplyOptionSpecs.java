package org.overlaplens.pipeline;

import java.nio.file.Paths;
import java.util.Arrays;

import org.overlaplens.fit.FitOptionSpecs;
import org.overlaplens.util.OptionSet;
import org.overlaplens.util.OptionSpec;
import org.overlaplens.util.OptionSpec.Kind;

/**
 * Every option of {@code apply} ({@link ApplyPipeline.Options}), declared once: the command line and the Fiji
 * command (Apply Lens Correction to TrakEM2 Project) are made from {@link #SET}, and
 * {@link ApplyPipeline.Options#validate()} checks its bounds. {@code --degree} has the fit's one range
 * ({@link FitOptionSpecs#MIN_DEGREE}..{@link FitOptionSpecs#MAX_DEGREE}).
 */
public final class ApplyOptionSpecs {

	public static final String INPUT = EstimateOptionSpecs.INPUT, EXISTING = "Existing corrections and positions";

	private ApplyOptionSpecs() {}

	public static final OptionSpec<ApplyPipeline.Options> PROJECT = OptionSpec.<ApplyPipeline.Options> of("project",
		Kind.TEXT, o -> o.project, (o, v) -> o.project = Paths.get(v.toString())).positional(0).required().label(
			"PROJECT.xml").group(INPUT).help("The TrakEM2 project (.xml or .xml.gz); not modified.").fiji(Fiji.PROJECT,
				Fiji.PROJECT_TIP);

	public static final OptionSpec<ApplyPipeline.Options> MODEL = OptionSpec.<ApplyPipeline.Options> of("--model",
		Kind.TEXT, o -> o.model, (o, v) -> o.model = Paths.get(v.toString())).required().label("RESULT.json").group(
			INPUT).help("result.json of estimate or fit (its \"model\").").fiji(Fiji.MODEL, Fiji.MODEL_TIP);

	public static final OptionSpec<ApplyPipeline.Options> OUT = OptionSpec.<ApplyPipeline.Options> of("--out",
		Kind.TEXT, o -> o.out, (o, v) -> o.out = Paths.get(v.toString())).required().label("CORRECTED.xml").group(INPUT)
		.help("The corrected project (a new file; .gz to compress). Never an input (the project, a tile image, the " +
			"model file).").fiji(Fiji.OUT, Fiji.OUT_TIP);

	/** Command line only: the Fiji command never overwrites (choose a new file). */
	public static final OptionSpec<ApplyPipeline.Options> FORCE = OptionSpec.<ApplyPipeline.Options> of("--force",
		Kind.FLAG, o -> o.force, (o, v) -> o.force = (Boolean) v).group(INPUT).help("Replace CORRECTED.xml if it " +
			"exists (an input is refused even so).");

	public static final OptionSpec<ApplyPipeline.Options> REPLACE = OptionSpec.<ApplyPipeline.Options> of("--replace",
		Kind.FLAG, o -> o.replace, (o, v) -> o.replace = (Boolean) v).group(EXISTING).help("Patches that already have " +
			"a lens correction: swap it for this one, keeping their other transforms in order.").fiji(Fiji.REPLACE,
				Fiji.REPLACE_TIP);

	public static final OptionSpec<ApplyPipeline.Options> APPEND = OptionSpec.<ApplyPipeline.Options> of("--append",
		Kind.FLAG, o -> o.append, (o, v) -> o.append = (Boolean) v).group(EXISTING).help("Patches that already have " +
			"a lens correction: add this one after it.").fiji(Fiji.APPEND, Fiji.APPEND_TIP);

	public static final OptionSpec<ApplyPipeline.Options> KEEP_POSITIONS = OptionSpec.<ApplyPipeline.Options> of(
		"--keep-positions", Kind.FLAG, o -> o.keepPositions, (o, v) -> o.keepPositions = (Boolean) v).group(EXISTING)
		.help("Keep the patches' positions instead of moving the tiles that RESULT.json placed to its " +
			"corrected_placements (for those who re-run the montage alignment anyway).").fiji(Fiji.KEEP_POSITIONS,
				Fiji.KEEP_POSITIONS_TIP);

	public static final OptionSpec<ApplyPipeline.Options> FORCE_SIZE = OptionSpec.<ApplyPipeline.Options> of(
		"--force-size", Kind.FLAG, o -> o.forceSize, (o, v) -> o.forceSize = (Boolean) v).group(EXISTING).help("Also " +
			"correct patches whose source size differs from the model's tile size.").fiji(Fiji.FORCE_SIZE,
				Fiji.FORCE_SIZE_TIP);

	public static final OptionSpec<ApplyPipeline.Options> PER_LAYER = OptionSpec.<ApplyPipeline.Options> of(
		"--per-layer", Kind.FLAG, o -> o.perLayer, (o, v) -> o.perLayer = (Boolean) v).group(EXISTING).help("RESULT" +
			".json is the pooled result of estimate --all-layers: the layers its \"layers_differing\" names (their " +
			"model differs from the others', see lens_by_layer.csv) get their own model, layer-Z/result.json beside " +
			"it; every other layer the pooled one.").fiji(Fiji.PER_LAYER, Fiji.PER_LAYER_TIP);

	public static final OptionSpec<ApplyPipeline.Options> ALLOW_DIFFERING_LAYERS = OptionSpec
		.<ApplyPipeline.Options> of("--allow-differing-layers", Kind.FLAG, o -> o.allowDifferingLayers, (o,
			v) -> o.allowDifferingLayers = (Boolean) v).group(EXISTING).help("RESULT.json is a pooled result whose " +
				"\"layers_differing\" names layers of PROJECT.xml: put the pooled model on them anyway (refused " +
				"otherwise; --per-layer gives them their own).").fiji(Fiji.ALLOW_DIFFERING_LAYERS,
					Fiji.ALLOW_DIFFERING_LAYERS_TIP);

	public static final OptionSpec<ApplyPipeline.Options> DEGREE = OptionSpec.<ApplyPipeline.Options> of("--degree",
		Kind.INTEGER, o -> o.degree, (o, v) -> o.degree = (Integer) v).label("D").group(FitOptionSpecs.GROUP).range(
			FitOptionSpecs.MIN_DEGREE, false, FitOptionSpecs.MAX_DEGREE).help("Degree of the NonLinearTransform fitted " +
				"to the model.").fiji(Fiji.DEGREE, Fiji.DEGREE_TIP);

	/** apply's options in the order of --help's usage line. */
	public static final OptionSet<ApplyPipeline.Options> SET = OptionSet.of(ApplyPipeline.Options::new, Arrays.asList(
		PROJECT, MODEL, OUT, FORCE), Arrays.asList(REPLACE, APPEND, KEEP_POSITIONS, FORCE_SIZE, PER_LAYER,
			ALLOW_DIFFERING_LAYERS), Arrays.asList(DEGREE));

	/** The Fiji dialog's labels and tooltips: constants, as SciJava reads them from annotations. */
	public static final class Fiji {

		private Fiji() {}

		public static final String PROJECT = "TrakEM2 project (.xml)";
		public static final String PROJECT_TIP = "The project to correct (never modified).";

		public static final String MODEL = "Overlap Lens result.json";
		public static final String MODEL_TIP = "The result.json of Estimate Lens Distortion (or the command line's " +
			"estimate or fit).";

		public static final String OUT = "Corrected project (.xml, new file; empty = PROJECT-corrected.xml)";
		public static final String OUT_TIP = "The corrected copy of the project; must not exist yet (with " +
			"CORRECTED.render_transform.json beside it). Empty: a new file beside the project (project-corrected.xml, " +
			"project-corrected-2.xml, ...).";

		public static final String REPLACE = "Replace an existing lens correction";
		public static final String REPLACE_TIP = "Patches that already have a lens correction: swap it for the new " +
			"one (otherwise apply refuses, naming the patch).";

		public static final String APPEND = "Append to an existing lens correction";
		public static final String APPEND_TIP = "Patches that already have a lens correction: add the new one after " +
			"it (otherwise apply refuses, naming the patch).";

		public static final String KEEP_POSITIONS = "Keep the patches' positions";
		public static final String KEEP_POSITIONS_TIP = "Keep the project's tile positions instead of moving the " +
			"tiles the estimate placed to its fitted placements (for those who re-run the montage anyway).";

		public static final String FORCE_SIZE = "Also correct patches of another size";
		public static final String FORCE_SIZE_TIP = "Correct patches whose size differs from the model's tile size " +
			"too (the polynomial extrapolates there).";

		public static final String PER_LAYER = "Each differing layer its own model";
		public static final String PER_LAYER_TIP = "The model is the pooled result.json of estimate --all-layers: " +
			"the layers its \"layers_differing\" names get their own model, layer-Z/result.json beside it; every " +
			"other layer the pooled one.";

		public static final String ALLOW_DIFFERING_LAYERS = "Pooled model on differing layers too";
		public static final String ALLOW_DIFFERING_LAYERS_TIP = "The model is a pooled result.json whose " +
			"\"layers_differing\" names layers of the project: put the pooled model on them anyway (refused " +
			"otherwise).";

		public static final String DEGREE = "Degree of the NonLinearTransform";
		public static final String DEGREE_TIP = "Polynomial degree of the correction written to TrakEM2.";
	}
}
