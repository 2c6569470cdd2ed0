package org.overlaplens.fiji;

import java.io.File;
import java.util.Collections;

import org.overlaplens.OverlapLensException;
import org.overlaplens.fit.FitOptionSpecs;
import org.overlaplens.fit.FitOptions;
import org.overlaplens.pipeline.EstimateOptionSpecs;
import org.overlaplens.pipeline.EstimateOptions;
import org.overlaplens.pipeline.EstimatePipeline;
import org.overlaplens.pipeline.EstimateResult;
import org.overlaplens.sift.SiftOptionSpecs;
import org.scijava.ItemVisibility;
import org.scijava.command.Command;
import org.scijava.plugin.Parameter;
import org.scijava.plugin.Plugin;
import org.scijava.widget.FileWidget;

/**
 * Plugins > Transform > Overlap Lens > Estimate Lens Distortion... - the {@code estimate} command of the
 * command line. Every option is a parameter named as its option of {@link EstimateOptionSpecs#SET} (the CLI's
 * {@code --offset-tolerance} is {@code offsetTolerance}), with that option's label, tooltip, default and checks;
 * the output folder is {@code out}, as in every Overlap Lens command. The fields of one project (project, out, tiles, layer) are
 * never remembered between runs, so a macro or headless run without them means what the command line means;
 * the method's knobs are.
 */
@Plugin(type = Command.class, menuPath = "Plugins>Transform>Overlap Lens>Estimate Lens Distortion...")
public class EstimateLensDistortionCommand extends OverlapLensCommand {

	/** Where every default comes from: the command line's, so a macro without an option means what the CLI does. */
	private static final EstimateOptions DEFAULTS = new EstimateOptions();

	// Labels and tooltips are the options model's (EstimateOptionSpecs.SET: its Fiji constants, SciJava reads
	// annotations); bounds and choices must be literals here, so EstimateLensDistortionCommandTest holds them to the
	// model. The field order is the dialog's. required = false: SciJava would cancel a macro call without one
	// silently, before run(); execute() names a missing project. The fields of one project are not remembered.

	// --- everyday: what to measure, where to write it

	@Parameter(style = FileWidget.OPEN_STYLE, persist = false, required = false, label = EstimateOptionSpecs.Fiji.PROJECT, description = EstimateOptionSpecs.Fiji.PROJECT_TIP)
	private File project;

	@Parameter(style = FileWidget.DIRECTORY_STYLE, persist = false, required = false, label = EstimateOptionSpecs.Fiji.OUT, description = EstimateOptionSpecs.Fiji.OUT_TIP)
	private File out;

	@Parameter(required = false, persist = false, label = EstimateOptionSpecs.Fiji.TILES, description = EstimateOptionSpecs.Fiji.TILES_TIP)
	private String tiles = "";

	@Parameter(required = false, persist = false, label = EstimateOptionSpecs.Fiji.LAYER, description = EstimateOptionSpecs.Fiji.LAYER_TIP)
	private String layer = "";

	@Parameter(choices = { "division", "division2", "brown", "polynomial", "smooth", "auto" }, label = FitOptionSpecs.Fiji.MODEL, description = FitOptionSpecs.Fiji.MODEL_TIP)
	private String model = DEFAULTS.fit.model.toString();

	@Parameter(min = "0", max = "" + EstimateOptions.MAX_THREADS, label = EstimateOptionSpecs.Fiji.THREADS, description = EstimateOptionSpecs.Fiji.THREADS_TIP)
	private int threads = 0;

	// --- when the tiles do not match well

	@Parameter(visibility = ItemVisibility.MESSAGE, persist = false, required = false)
	private final String matchingHeading = "<html><b>Matching</b> (when tiles do not match well)";

	@Parameter(min = "1", max = "" + (int) EstimateOptions.MAX_OFFSET_TOLERANCE, label = EstimateOptionSpecs.Fiji.OFFSET_TOLERANCE, description = EstimateOptionSpecs.Fiji.OFFSET_TOLERANCE_TIP)
	private double offsetTolerance = DEFAULTS.offsetTolerance;

	@Parameter(choices = { "translation", "rigid", "similarity", "affine", "auto" }, label = FitOptionSpecs.Fiji.TILE_MODEL, description = FitOptionSpecs.Fiji.TILE_MODEL_TIP)
	private String tileModel = DEFAULTS.fit.tileModelLabel();

	@Parameter(label = SiftOptionSpecs.Fiji.UPSAMPLE, description = SiftOptionSpecs.Fiji.UPSAMPLE_TIP)
	private boolean upsample = DEFAULTS.sift.upsample;

	@Parameter(min = "0", max = "0.999", stepSize = "0.005", label = SiftOptionSpecs.Fiji.CONTRAST_THRESHOLD, description = SiftOptionSpecs.Fiji.CONTRAST_THRESHOLD_TIP)
	private double contrastThreshold = DEFAULTS.sift.contrastThreshold;

	@Parameter(choices = { "overlaplens", "mpicbg" }, label = SiftOptionSpecs.Fiji.FEATURES, description = SiftOptionSpecs.Fiji.FEATURES_TIP)
	private String features = DEFAULTS.sift.features.toString();

	@Parameter(min = "1", max = "10000", label = EstimateOptionSpecs.Fiji.NORM, description = EstimateOptionSpecs.Fiji.NORM_TIP)
	private double norm = DEFAULTS.norm;

	@Parameter(min = "1", max = "10000", label = EstimateOptionSpecs.Fiji.WINDOW, description = EstimateOptionSpecs.Fiji.WINDOW_TIP)
	private double window = DEFAULTS.window;

	@Parameter(min = "" + FitOptionSpecs.MIN_DEGREE, max = "" + FitOptionSpecs.MAX_DEGREE, label = FitOptionSpecs.Fiji.DEGREE, description = FitOptionSpecs.Fiji.DEGREE_TIP)
	private int degree = DEFAULTS.fit.degree;

	// --- reproducing the method's experiments

	@Parameter(visibility = ItemVisibility.MESSAGE, persist = false, required = false)
	private final String methodHeading = "<html><b>Method reproduction</b> (the method report's experiments)";

	@Parameter(choices = { "reprojection", "paper" }, label = FitOptionSpecs.Fiji.OBJECTIVE, description = FitOptionSpecs.Fiji.OBJECTIVE_TIP)
	private String objective = DEFAULTS.fit.objective.toString();

	@Parameter(choices = { "none", "r1", "r2", "r4" }, label = FitOptionSpecs.Fiji.REGULARIZER, description = FitOptionSpecs.Fiji.REGULARIZER_TIP)
	private String regularizer = DEFAULTS.fit.regularizer.toString();

	@Parameter(min = "0", label = FitOptionSpecs.Fiji.LAMBDA, description = FitOptionSpecs.Fiji.LAMBDA_TIP)
	private double lambda = DEFAULTS.fit.lambda;

	@Parameter(min = "1", max = "10000", label = EstimateOptionSpecs.Fiji.ANALYSIS_WINDOW, description = EstimateOptionSpecs.Fiji.ANALYSIS_WINDOW_TIP)
	private double analysisWindow = DEFAULTS.analysisWindow;

	@Parameter(required = false, label = EstimateOptionSpecs.Fiji.SWEEP_DX, description = EstimateOptionSpecs.Fiji.SWEEP_DX_TIP)
	private String sweepDx = "";

	@Parameter(required = false, label = EstimateOptionSpecs.Fiji.SWEEP_DY, description = EstimateOptionSpecs.Fiji.SWEEP_DY_TIP)
	private String sweepDy = "";

	@Parameter(min = "2", max = "" + FitOptions.MAX_FOLDS, label = FitOptionSpecs.Fiji.FOLDS, description = FitOptionSpecs.Fiji.FOLDS_TIP)
	private int folds = DEFAULTS.fit.folds;

	@Parameter(label = FitOptionSpecs.Fiji.SEED, description = FitOptionSpecs.Fiji.SEED_TIP)
	private long seed = DEFAULTS.fit.seed;

	@Parameter(style = FileWidget.OPEN_STYLE, persist = false, required = false, label = EstimateOptionSpecs.Fiji.PRIOR, description = EstimateOptionSpecs.Fiji.PRIOR_TIP)
	private File prior;

	@Override
	protected String title() {
		return "Estimate Lens Distortion";
	}

	@Override
	protected void execute() {
		if (DefaultOutput.unset(project)) throw OverlapLensException.badOption("project is required: the TrakEM2 " +
			"project (.xml) or render tile specs (.json) to measure, e.g. project=[/data/project.xml]");
		if (DefaultOutput.unset(out)) {
			out = DefaultOutput.besideProject(project, "-lens", "");
			log().info("Overlap Lens: no output folder given (out); writing to " + out);
		}
		final EstimateOptions o = options();
		final EstimateResult result = new EstimatePipeline(o, progress()).run();
		show(result.figures(), result.tables());
		log().info("Overlap Lens: report written to " + result.report());
	}

	/** The parameters as estimate's options, checked as on the command line (errors name the parameters here). */
	EstimateOptions options() {
		final boolean dx = !nz(sweepDx).isEmpty(), dy = !nz(sweepDy).isEmpty();
		if (dx != dy) throw OverlapLensException.badOption("sweepDx and sweepDy go together");
		final EstimateOptions o = ModelParameters.into(this, EstimateOptionSpecs.SET, new EstimateOptions());
		o.commandLine = Collections.singletonList(macroLine());
		o.validate();
		return o;
	}

	/** The macro line that repeats this run, with absolute paths (pastes into the macro editor as it is). */
	String macroLine() {
		return ModelParameters.macroLine(this, "Estimate Lens Distortion...", EstimateOptionSpecs.SET);
	}

	private static String nz(final String s) {
		return s == null ? "" : s.trim();
	}
}
