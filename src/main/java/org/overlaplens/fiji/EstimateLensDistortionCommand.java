package org.overlaplens.fiji;

import java.io.File;
import java.util.Collections;

import org.overlaplens.OverlapLensException;
import org.overlaplens.pipeline.EstimateOptions;
import org.overlaplens.pipeline.EstimatePipeline;
import org.overlaplens.pipeline.EstimateResult;
import org.overlaplens.pipeline.SweepRange;
import org.overlaplens.sift.FeatureSource;
import org.overlaplens.util.Choices;
import org.overlaplens.util.NumberText;
import org.scijava.ItemVisibility;
import org.scijava.command.Command;
import org.scijava.plugin.Parameter;
import org.scijava.plugin.Plugin;
import org.scijava.widget.FileWidget;

/**
 * Plugins > Transform > Overlap Lens > Estimate Lens Distortion... - the {@code estimate} command of the
 * command line. Every option is a parameter named as the field of {@link EstimateOptions} (the CLI's
 * {@code --offset-tolerance} is {@code offsetTolerance}), with the CLI's default and checks; the output folder
 * is {@code out}, as in every Overlap Lens command. The fields of one project (project, out, tiles, layer) are
 * never remembered between runs, so a macro or headless run without them means what the command line means;
 * the method's knobs are.
 */
@Plugin(type = Command.class, menuPath = "Plugins>Transform>Overlap Lens>Estimate Lens Distortion...")
public class EstimateLensDistortionCommand extends OverlapLensCommand {

	/** Where every default comes from: the command line's, so a macro without an option means what the CLI does. */
	private static final EstimateOptions DEFAULTS = new EstimateOptions();

	// --- everyday: what to measure, where to write it

	// required = false: SciJava would cancel a macro call without them silently, before run(); execute() names them
	@Parameter(label = "TrakEM2 project (.xml) or render tile specs (.json)", style = FileWidget.OPEN_STYLE,
		persist = false, required = false, description = "The montage to measure (never modified).")
	private File project;

	@Parameter(label = "Output folder (empty = PROJECT-lens beside the project)", style = FileWidget.DIRECTORY_STYLE,
		persist = false, required = false, description = "Where result.json, corrected.xml, report.html and the " +
			"figures go. A rerun replaces only files an earlier estimate wrote there and nobody changed since. " +
			"Empty: a new folder beside the project, named after it (project-lens, project-lens-2, ...).")
	private File out;

	@Parameter(label = "Tiles (first = fixed; empty = all)", required = false, persist = false,
		description = "The patches to use, comma-separated, each a patch index in document order within the layer, " +
			"oid:N for the patch with that oid, or its image file name, e.g. 0,1,2,3 or oid:17,tile_r1_c2.tif; the " +
			"first is held fixed. Empty: every patch of the layer.")
	private String tiles = "";

	@Parameter(label = "Layer z (empty = first with two patches)", required = false, persist = false,
		description = "The layer's z (the nearest within 1e-6 relative). Empty: the first layer with two or more " +
			"patches.")
	private String layer = "";

	// choices must be constants in an annotation: EstimateLensDistortionCommandTest checks them against the enums
	@Parameter(label = "Lens model", choices = { "division", "division2", "brown", "polynomial", "smooth", "auto" },
		description = "auto (default): chosen by spatial cross-validation, see below; division with tile model " +
			"translation: the method's own path, its one-parameter radial model; smooth: the polynomial of the degree with " +
			"a bending penalty over the whole tile, its weight by cross-validation; auto: chosen by spatial " +
			"cross-validation over blocks of the tile plus each correction's uncertainty over the tile (the simplest " +
			"within one standard error of the best, its uncertainty bounded).")
	private String model = DEFAULTS.fit.model.toString();

	@Parameter(label = "Threads (0 = all cores)", min = "0", max = "" + EstimateOptions.MAX_THREADS,
		description = "Threads for SIFT, matching and the fit; the result does not depend on it.")
	private int threads = 0;

	// --- when the tiles do not match well

	@Parameter(visibility = ItemVisibility.MESSAGE, persist = false, required = false)
	private final String matchingHeading = "<html><b>Matching</b> (when tiles do not match well)";

	@Parameter(label = "Largest error of the project's offsets (px)", min = "1", max = "" +
		(int) EstimateOptions.MAX_OFFSET_TOLERANCE, description = "How far the project's tile positions may be off; " +
			"at most 2000 px and half the tile. Raise it when a tile finds no reliable matches.")
	private double offsetTolerance = DEFAULTS.offsetTolerance;

	@Parameter(label = "Tile model", choices = { "translation", "rigid", "similarity", "affine", "auto" },
		description = "How each tile may be placed: auto (default): chosen by spatial cross-validation over " +
			"blocks of the tile; translation for tiles as the microscope took them (the method's); rigid, " +
			"similarity or affine after a montage alignment rotated or scaled them.")
	private String tileModel = DEFAULTS.fit.tileModelLabel();

	@Parameter(label = "Upsample (small, low-contrast tiles; slower)", description = "Double each overlap before " +
		"SIFT (as OpenCV does by default): about 4x the features on tiles up to about 2048 px, about 4x the SIFT time.")
	private boolean upsample = DEFAULTS.sift.upsample;

	@Parameter(label = "SIFT contrast threshold", min = "0", max = "0.999", stepSize = "0.005", description =
		"SIFT's contrast threshold on [0,1] intensities (OpenCV's convention); lower finds more features in flat " +
			"images.")
	private double contrastThreshold = DEFAULTS.sift.contrastThreshold;

	@Parameter(label = "Features (whose SIFT)", choices = { "overlaplens", "mpicbg" }, description = "overlaplens: " +
		"the plugin's own SIFT; mpicbg: mpicbg's FloatArray2DSIFT (TrakEM2's, shipped with Fiji) at full " +
		"resolution, its own thresholds and orientations. Matching, fit and verdict are the same after either.")
	private String features = DEFAULTS.sift.features.toString();

	@Parameter(label = "Descriptor distance threshold t (OpenCV units)", min = "1", max = "10000", description =
		"A feature matches only when its descriptor is closer than this (the method's t = 200).")
	private double norm = DEFAULTS.norm;

	@Parameter(label = "Matching window w (px)", min = "1", max = "10000", description = "A feature of the other " +
		"tile matches only within this many px of the predicted position (the method's w = 10); at most half the tile.")
	private double window = DEFAULTS.window;

	@Parameter(label = "Degree of the NonLinearTransform", min = "" + EstimateOptions.MIN_DEGREE, max = "" +
		EstimateOptions.MAX_DEGREE, description = "Polynomial degree of the correction written to TrakEM2 (and of " +
			"the polynomial model).")
	private int degree = DEFAULTS.fit.degree;

	// --- reproducing the method's experiments

	@Parameter(visibility = ItemVisibility.MESSAGE, persist = false, required = false)
	private final String methodHeading = "<html><b>Method reproduction</b> (the method report's experiments)";

	@Parameter(label = "Objective", choices = { "reprojection", "paper" }, description = "reprojection: raw-pixel " +
		"residuals with the offsets estimated jointly (recommended); paper: the method's mean distance D (eq. 3), " +
		"offsets fixed.")
	private String objective = DEFAULTS.fit.objective.toString();

	@Parameter(label = "Regularizer (paper objective)", choices = { "none", "r1", "r2", "r4" }, description =
		"The method's regularisers of the centre (eq. 4-6), for the paper objective and the sweep.")
	private String regularizer = DEFAULTS.fit.regularizer.toString();

	@Parameter(label = "Regularizer weight lambda", min = "0", description = "Weight of the regulariser (finite, " +
		">= 0).")
	private double lambda = DEFAULTS.fit.lambda;

	@Parameter(label = "Matching window of the method's analyses (px)", min = "1", max = "10000", description =
		"Window w of Figure 1 and Table 2 on the 4-way overlap (the method's w = 59).")
	private double analysisWindow = DEFAULTS.analysisWindow;

	@Parameter(label = "Offset sweep dx START:STOP:STEP (empty = none)", required = false, description = "The " +
		"method's sweep of the second tile's offset in x, e.g. -50:50:5 (with sweepDy; at most 10000 cells).")
	private String sweepDx = "";

	@Parameter(label = "Offset sweep dy START:STOP:STEP (empty = none)", required = false, description = "... and " +
		"in y, e.g. -10:10:5.")
	private String sweepDy = "";

	@Parameter(label = "Folds of the held-out validation", min = "2", max = "" + EstimateOptions.MAX_FOLDS,
		description = "k of the k-fold held-out residual (each fold is a fit).")
	private int folds = DEFAULTS.fit.folds;

	@Parameter(label = "Seed", description = "Seed of every random choice (the same seed gives the same result).")
	private long seed = DEFAULTS.fit.seed;

	// a file like project and out: not remembered, so a macro or headless run names it or has none
	@Parameter(label = "Prior calibration (empty = none)", style = FileWidget.OPEN_STYLE, persist = false, required =
		false, description = "An earlier calibration of this camera to update and check (--prior): a render lens " +
			"transform spec, a TrakEM2 NonLinearTransform data string file or an earlier result.json. The verdict says " +
			"prior_holds, drifted or prior_contradicted.")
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
		final EstimateOptions o = new EstimateOptions();
		o.project = project == null ? null : project.toPath();
		o.outDir = out == null ? null : out.toPath();
		o.selectTiles(nz(tiles).isEmpty() ? null : java.util.Arrays.asList(tiles.trim().split("\\s*,\\s*")));
		if (!nz(layer).isEmpty()) {
			try {
				o.layer = Double.valueOf(layer.trim());
			}
			catch (final NumberFormatException e) {
				throw OverlapLensException.badOption("layer '" + layer + "' is not a z value");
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
		if (!DefaultOutput.unset(prior)) o.fit.prior = org.overlaplens.pipeline.PriorFile.read(prior.getPath());
		o.sift.upsample = upsample;
		o.sift.contrastThreshold = contrastThreshold;
		o.sift.features = Choices.parse("features", features, FeatureSource.values());
		final boolean dx = !nz(sweepDx).isEmpty(), dy = !nz(sweepDy).isEmpty();
		if (dx != dy) throw OverlapLensException.badOption("sweepDx and sweepDy go together");
		if (dx) {
			o.sweepDx = SweepRange.parse("sweepDx", sweepDx.trim());
			o.sweepDy = SweepRange.parse("sweepDy", sweepDy.trim());
		}
		if (threads > 0) o.threads = threads;
		else if (threads < 0) throw OverlapLensException.badOption("threads must be 0 (all cores) or more, not " + threads);
		o.commandLine = Collections.singletonList(macroLine());
		o.validate();
		return o;
	}

	/**
	 * The macro line that repeats this run, with absolute paths (pastes into the macro editor as it is). Every
	 * parameter is given, booleans as {@code key=true|false}: ImageJ2's macro layer ignores a bare key, and a
	 * parameter left out takes the value remembered from the last run.
	 */
	String macroLine() {
		return "run(\"Estimate Lens Distortion...\", \"project=[" + absolute(project) + "] out=[" + absolute(out) +
			"] tiles=[" + nz(tiles) + "] layer=[" + nz(layer) + "] model=" + model + " threads=" + threads +
			" offsettolerance=" + NumberText.integerOrShortest(offsetTolerance) + " tilemodel=" + tileModel + " upsample=" + upsample +
			" contrastthreshold=" + NumberText.integerOrShortest(contrastThreshold) + " features=" + features + " norm=" + NumberText.integerOrShortest(norm) + " window=" + NumberText.integerOrShortest(window) +
			" degree=" + degree + " objective=" + objective + " regularizer=" + regularizer + " lambda=" + NumberText.integerOrShortest(lambda) +
			" analysiswindow=" + NumberText.integerOrShortest(analysisWindow) + " sweepdx=[" + nz(sweepDx) + "] sweepdy=[" + nz(sweepDy) +
			"] folds=" + folds + " seed=" + seed + " prior=[" + (DefaultOutput.unset(prior) ? "" : absolute(prior)) + "]" +
			"\");";
	}

	private static String absolute(final File f) {
		return f == null ? "" : f.getAbsolutePath();
	}

	private static String nz(final String s) {
		return s == null ? "" : s.trim();
	}
}
