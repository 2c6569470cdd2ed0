package org.overlaplens.fiji;

import java.io.File;

import org.overlaplens.pipeline.EstimateOptions;
import org.overlaplens.pipeline.EstimatePipeline;
import org.overlaplens.pipeline.EstimateResult;
import org.overlaplens.pipeline.SweepRange;
import org.scijava.command.Command;
import org.scijava.plugin.Parameter;
import org.scijava.plugin.Plugin;
import org.scijava.widget.FileWidget;

/**
 * Plugins > Transform > Overlap Lens > Estimate Lens Distortion... - the {@code estimate} command of the
 * command line, with the same option names, so macros and headless runs read like the CLI.
 */
@Plugin(type = Command.class, menuPath = "Plugins>Transform>Overlap Lens>Estimate Lens Distortion...")
public class EstimateLensDistortionCommand extends OverlapLensCommand {

	/** Where every default comes from: the command line's, so a macro without an option means what the CLI does. */
	private static final EstimateOptions DEFAULTS = new EstimateOptions();

	@Parameter(label = "TrakEM2 project (.xml)", style = FileWidget.OPEN_STYLE)
	private File project;

	@Parameter(label = "Output folder", style = FileWidget.DIRECTORY_STYLE)
	private File outputDir;

	@Parameter(label = "Tiles (indices, first = fixed; empty = all)", required = false)
	private String tiles = "";

	@Parameter(label = "Layer z (empty = first with two patches)", required = false)
	private String layer = "";

	@Parameter(label = "Descriptor distance threshold t (OpenCV units)", min = "1")
	private double norm = DEFAULTS.norm;

	@Parameter(label = "Matching window w (px)", min = "1")
	private double window = DEFAULTS.window;

	@Parameter(label = "Matching window of the report's analyses (px)", min = "1")
	private double analysisWindow = DEFAULTS.analysisWindow;

	@Parameter(label = "Largest error of the project's offsets (px)", min = "1")
	private double offsetTolerance = DEFAULTS.offsetTolerance;

	// choices must be constants in an annotation: EstimateLensDistortionCommandTest checks them against the enums
	@Parameter(label = "Model", choices = { "division", "division2", "brown", "polynomial", "auto" })
	private String model = DEFAULTS.fit.model.toString();

	@Parameter(label = "Objective", choices = { "reprojection", "paper" })
	private String objective = DEFAULTS.fit.objective.toString();

	@Parameter(label = "Regularizer (paper objective)", choices = { "none", "r1", "r2", "r4" })
	private String regularizer = DEFAULTS.fit.regularizer.toString();

	@Parameter(label = "Regularizer weight lambda")
	private double lambda = DEFAULTS.fit.lambda;

	@Parameter(label = "Tile model", choices = { "translation", "rigid", "similarity", "affine" })
	private String tileModel = DEFAULTS.fit.tileModel.toString();

	@Parameter(label = "Degree of the NonLinearTransform (and polynomial model)", min = "1", max = "9")
	private int degree = DEFAULTS.fit.degree;

	@Parameter(label = "Folds of the held-out validation", min = "2", max = "100")
	private int folds = DEFAULTS.fit.folds;

	@Parameter(label = "Seed")
	private long seed = DEFAULTS.fit.seed;

	@Parameter(label = "Upsample (more features on small, low-contrast tiles; slower)")
	private boolean upsample = DEFAULTS.sift.upsample;

	@Parameter(label = "SIFT contrast threshold", min = "0", max = "1")
	private double contrastThreshold = DEFAULTS.sift.contrastThreshold;

	@Parameter(label = "Offset sweep dx START:STOP:STEP (empty = none)", required = false)
	private String sweepDx = "";

	@Parameter(label = "Offset sweep dy START:STOP:STEP (empty = none)", required = false)
	private String sweepDy = "";

	@Parameter(label = "Threads (0 = all cores)", min = "0")
	private int threads = 0;

	@Override
	protected void execute() {
		final EstimateOptions o = options();
		final EstimateResult result = new EstimatePipeline(o, progress()).run();
		show(result.figures(), result.tables());
		log().info("Overlap Lens: report written to " + result.report());
	}

	/** The parameters as estimate's options, checked as on the command line (names as there, --model ...). */
	EstimateOptions options() {
		final EstimateOptions o = new EstimateOptions();
		o.project = project == null ? null : project.toPath();
		o.outDir = outputDir == null ? null : outputDir.toPath();
		o.tiles = parseTiles(tiles);
		if (layer != null && !layer.trim().isEmpty()) {
			try {
				o.layer = Double.valueOf(layer.trim());
			}
			catch (final NumberFormatException e) {
				throw new org.overlaplens.OverlapLensException("layer '" + layer + "' is not a z value");
			}
		}
		o.norm = norm;
		o.window = window;
		o.analysisWindow = analysisWindow;
		o.offsetTolerance = offsetTolerance;
		o.fit.parseChoices(model, objective, regularizer, tileModel);
		o.fit.lambda = lambda;
		o.fit.degree = degree;
		o.fit.folds = folds;
		o.fit.seed = seed;
		o.sift.upsample = upsample;
		o.sift.contrastThreshold = contrastThreshold;
		final boolean dx = sweepDx != null && !sweepDx.trim().isEmpty(), dy = sweepDy != null && !sweepDy.trim().isEmpty();
		if (dx != dy) throw new org.overlaplens.OverlapLensException("sweepDx and sweepDy go together");
		if (dx) {
			o.sweepDx = SweepRange.parse("sweepDx", sweepDx.trim());
			o.sweepDy = SweepRange.parse("sweepDy", sweepDy.trim());
		}
		if (threads > 0) o.threads = threads;
		o.commandLine = java.util.Arrays.asList("run(\"Estimate Lens Distortion...\", \"project=[" + project +
			"] outputdir=[" + outputDir + "] tiles=[" + nz(tiles) + "] layer=[" + nz(layer) + "] norm=" + norm +
			" window=" + window + " analysiswindow=" + analysisWindow + " offsettolerance=" + offsetTolerance +
			" model=" + model + " objective=" + objective + " regularizer=" + regularizer + " lambda=" + lambda +
			" tilemodel=" + tileModel + " degree=" + degree + " folds=" + folds + " seed=" + seed + (upsample ? " upsample" : "") +
			" contrastthreshold=" + contrastThreshold + " sweepdx=[" +
			nz(sweepDx) + "] sweepdy=[" + nz(sweepDy) + "] threads=" + threads + "\");");
		o.validate();
		return o;
	}

	private static String nz(final String s) {
		return s == null ? "" : s.trim();
	}

	static int[] parseTiles(final String text) {
		if (text == null || text.trim().isEmpty()) return null;
		final String[] f = text.trim().split("\\s*,\\s*");
		final int[] t = new int[f.length];
		for (int i = 0; i < f.length; i++) {
			try {
				t[i] = Integer.parseInt(f[i]);
			}
			catch (final NumberFormatException e) {
				throw new org.overlaplens.OverlapLensException("tiles '" + text + "': expected indices like 0,1,2,3");
			}
		}
		return t;
	}
}
