package org.overlaplens.pipeline;

import java.nio.file.Paths;
import java.util.Arrays;
import java.util.List;

import org.overlaplens.OverlapLensException;
import org.overlaplens.fit.FitOptionSpecs;
import org.overlaplens.fit.FitOptions;
import org.overlaplens.sift.SiftOptionSpecs;
import org.overlaplens.util.OptionSet;
import org.overlaplens.util.OptionSpec;
import org.overlaplens.util.OptionSpec.Kind;

/**
 * Every option of {@code estimate}, declared once: the command line, the Fiji command, the Spark job,
 * {@link EstimateOptions#validate()}, result.json's "options" and docs/cli.md's table are made from {@link #SET}.
 * Groups: input and output, matching, the fit's ({@link FitOptionSpecs}), the method's sweep, SIFT's
 * ({@link SiftOptionSpecs}), the run.
 */
public final class EstimateOptionSpecs {

	public static final String INPUT = "Input and output", MATCHING = "Matching", SWEEP = "The method's offset sweep",
		RUN = "Run";

	private EstimateOptionSpecs() {}

	public static final OptionSpec<EstimateOptions> PROJECT = OptionSpec.<EstimateOptions> of("project", Kind.TEXT,
		o -> o.project, (o, v) -> o.project = Paths.get(v.toString())).positional(0).required().label("PROJECT.xml").group(INPUT)
		.help("TrakEM2 project (.xml or .xml.gz), or render tile specs (.json: an array of tile specs or render's " +
			"resolved tiles; one layer per z; file: image URLs).").fiji(Fiji.PROJECT, Fiji.PROJECT_TIP);

	public static final OptionSpec<EstimateOptions> OUT = OptionSpec.<EstimateOptions> of("--out", Kind.TEXT,
		o -> o.outDir, (o, v) -> o.outDir = Paths.get(v.toString())).label("DIR").group(INPUT).defaultText("required " +
			"unless --list-tiles").help("Output folder. A rerun replaces only files an earlier estimate wrote there " +
				"and nobody changed since (DIR/.overlaplens-outputs.json); any other file of an output name makes it " +
				"refuse; a failed run leaves every earlier output as it was.").fiji(Fiji.OUT, Fiji.OUT_TIP);

	public static final OptionSpec<EstimateOptions> TILES = OptionSpec.<EstimateOptions> of("--tiles", Kind.TEXT,
		EstimateOptionSpecs::tilesText, (o, v) -> o.selectTiles(Arrays.asList(v.toString().split("\\s*,\\s*")))).label(
			"T,T,...").group(INPUT).defaultText("all patches of the layer").key("tiles", EstimateOptionSpecs::tilesText)
		.help("The patches to use, each a patch index in document order within the layer (0 = first t2_patch), oid:N " +
			"(the patch's oid) or its image file name; the first is the fixed tile. --list-tiles shows them.")
				.fiji(Fiji.TILES, Fiji.TILES_TIP);

	public static final OptionSpec<EstimateOptions> LAYER = OptionSpec.<EstimateOptions> of("--layer", Kind.NUMBER,
		o -> o.layer, EstimateOptionSpecs::setLayer).label("Z").group(INPUT).defaultText("the first layer with two or " +
			"more patches").key("layer", o -> o.layer == null ? "first with two or more patches" : o.layer).help("The " +
				"layer's z (the nearest within 1e-6 relative).").fiji(Fiji.LAYER, Fiji.LAYER_TIP);

	/** Not in result.json's options: each layer's result.json and the pooled one keep their bytes. */
	public static final OptionSpec<EstimateOptions> ALL_LAYERS = OptionSpec.<EstimateOptions> of("--all-layers",
		Kind.FLAG, o -> o.allLayers, (o, v) -> o.allLayers = (Boolean) v).group(INPUT).help("Every layer with two or " +
			"more patches into DIR/layer-Z/ (the outputs of --layer Z), then one model pooled over them (one camera) in " +
			"DIR: result.json, matches.csv, lens_by_layer.csv and .png; layers whose model differs from the others' are " +
			"left out of the pool (apply --per-layer gives them their own). Excludes --layer, --tiles and the sweep.");

	public static final OptionSpec<EstimateOptions> NORM = OptionSpec.<EstimateOptions> of("--norm", Kind.NUMBER,
		o -> o.norm, (o, v) -> o.norm = (Double) v).label("T").group(MATCHING).range(0, true, 1e4).key("norm").help(
			"Descriptor L2 distance threshold, OpenCV units (the report's t).").fiji(Fiji.NORM, Fiji.NORM_TIP);

	public static final OptionSpec<EstimateOptions> WINDOW = OptionSpec.<EstimateOptions> of("--window", Kind.NUMBER,
		o -> o.window, (o, v) -> o.window = (Double) v).label("W").group(MATCHING).range(0, true, 1e4).key("window")
		.help("Matching window in px for the fit, at most half the tile.").fiji(Fiji.WINDOW, Fiji.WINDOW_TIP);

	public static final OptionSpec<EstimateOptions> ANALYSIS_WINDOW = OptionSpec.<EstimateOptions> of(
		"--analysis-window", Kind.NUMBER, o -> o.analysisWindow, (o, v) -> o.analysisWindow = (Double) v).label("W")
		.group(MATCHING).range(0, true, 1e4).key("analysis_window").help("Matching window in px for Figure 1 and " +
			"Table 2 (as in the report).").fiji(Fiji.ANALYSIS_WINDOW, Fiji.ANALYSIS_WINDOW_TIP);

	public static final OptionSpec<EstimateOptions> OFFSET_TOLERANCE = OptionSpec.<EstimateOptions> of(
		"--offset-tolerance", Kind.NUMBER, o -> o.offsetTolerance, (o, v) -> o.offsetTolerance = (Double) v).label("PX")
		.group(MATCHING).range(0, true, EstimateOptions.MAX_OFFSET_TOLERANCE).key("offset_tolerance").help("Largest " +
			"error of the project's offsets to correct before matching, at most half the tile.")
				.fiji(Fiji.OFFSET_TOLERANCE, Fiji.OFFSET_TOLERANCE_TIP);

	public static final OptionSpec<EstimateOptions> STRICT = OptionSpec.<EstimateOptions> of("--strict", Kind.FLAG,
		o -> o.strict, (o, v) -> o.strict = (Boolean) v).group(MATCHING).help("Refuse a tile that overlaps no other " +
			"tile; without it such a tile is left out with a warning naming it.");

	/** fit, plan and estimate: the calibration file read into {@link FitOptions#prior}. */
	public static final OptionSpec<FitOptions> PRIOR = OptionSpec.<FitOptions> of("--prior", Kind.TEXT, o -> o.prior ==
		null ? null : o.prior.source, (o, v) -> o.prior = PriorFile.read(v.toString())).label("FILE[#N]").group(
			FitOptionSpecs.GROUP).defaultText("none").help("An earlier calibration of this camera to update rather " +
				"than fit afresh: a render lens transform spec (NonLinearCoordinateTransform, alone or with its " +
				"AffineModel2D; FILE.json#N picks the N-th of a collection), a TrakEM2 NonLinearTransform data string " +
				"file, or an earlier result.json. The verdict says prior_holds, drifted or prior_contradicted " +
				"(docs/cli.md).").fiji(Fiji.PRIOR, Fiji.PRIOR_TIP);

	public static final OptionSpec<EstimateOptions> SWEEP_DX = OptionSpec.<EstimateOptions> of("--sweep-dx", Kind.TEXT,
		o -> o.sweepDx, (o, v) -> o.sweepDx = SweepRange.parse("--sweep-dx", v.toString())).label("A:B:S").group(SWEEP)
		.defaultText("no sweep").key("sweep_dx", o -> o.sweepDx == null ? null : o.sweepDx.toString()).help("The " +
			"report's offset sweep of the second tile's origin in x, e.g. -50:50:5 (with --sweep-dy; at most 10000 " +
			"cells in all; Figures 2-5).").fiji(Fiji.SWEEP_DX, Fiji.SWEEP_DX_TIP);

	public static final OptionSpec<EstimateOptions> SWEEP_DY = OptionSpec.<EstimateOptions> of("--sweep-dy", Kind.TEXT,
		o -> o.sweepDy, (o, v) -> o.sweepDy = SweepRange.parse("--sweep-dy", v.toString())).label("A:B:S").group(SWEEP)
		.defaultText("no sweep").key("sweep_dy", o -> o.sweepDy == null ? null : o.sweepDy.toString()).help("... and " +
			"in y, e.g. -10:10:5.").fiji(Fiji.SWEEP_DY, Fiji.SWEEP_DY_TIP);

	/** Every command's {@code --threads N}: 0 means all cores (absent on the command line too); results never depend on it. */
	public static <O> OptionSpec<O> threads(final java.util.function.Function<O, Integer> get,
		final java.util.function.ObjIntConsumer<O> set, final String what, final String fijiTip)
	{
		return OptionSpec.<O> of("--threads", Kind.INTEGER, o -> get.apply(o), (o, v) -> set.accept(o, threadCount(
			(Integer) v))).label("N").group(RUN).defaultText("0 (all cores)").fiji(Fiji.THREADS, fijiTip).help(what +
				"; 0: all cores. Results do not depend on it.");
	}

	/** {@code --threads}' value: 0 is all cores; a negative count is refused naming the option. */
	public static int threadCount(final int n) {
		if (n == 0) return Runtime.getRuntime().availableProcessors();
		if (n < 0) throw OverlapLensException.badOption("--threads must be 0 (all cores) or a positive count, not " + n);
		return n;
	}

	public static final OptionSpec<EstimateOptions> THREADS = EstimateOptionSpecs.<EstimateOptions> threads(
		o -> o.threads, (o, n) -> o.threads = n,
		"Threads for SIFT, matching and the fit", Fiji.THREADS_TIP).range(1, false, EstimateOptions.MAX_THREADS);

	/** The fit's group and --prior, as estimate, fit and plan take them (on their options' {@code fit}). */
	public static final List<OptionSpec<FitOptions>> FIT_WITH_PRIOR;
	static {
		final List<OptionSpec<FitOptions>> l = new java.util.ArrayList<>(FitOptionSpecs.ALL);
		l.add(PRIOR);
		FIT_WITH_PRIOR = java.util.Collections.unmodifiableList(l);
	}

	/** estimate's options in the order of --help, the docs' table and result.json's "options". */
	public static final OptionSet<EstimateOptions> SET = OptionSet.of(EstimateOptions::new, Arrays.asList(PROJECT, OUT,
		TILES, LAYER, ALL_LAYERS), Arrays.asList(NORM, WINDOW, ANALYSIS_WINDOW, OFFSET_TOLERANCE, STRICT), OptionSpec.on(
			FIT_WITH_PRIOR, o -> o.fit), Arrays.asList(SWEEP_DX, SWEEP_DY), OptionSpec.on(SiftOptionSpecs.ESTIMATE,
				o -> o.sift), Arrays.asList(THREADS));

	private static Object tilesText(final EstimateOptions o) {
		return o.tileNames != null ? String.join(",", o.tileNames) : o.tiles == null ? "all" : Arrays.toString(o.tiles);
	}

	private static void setLayer(final EstimateOptions o, final Object v) {
		if (v instanceof Double) o.layer = (Double) v;
		else try {
			o.layer = Double.valueOf(v.toString());
		}
		catch (final NumberFormatException e) {
			throw OverlapLensException.badOption("--layer '" + v + "' is not a z value");
		}
	}

	/** The Fiji dialog's labels and tooltips: constants, as SciJava reads them from annotations. */
	public static final class Fiji {

		private Fiji() {}

		public static final String PROJECT = "TrakEM2 project (.xml) or render tile specs (.json)";
		public static final String PROJECT_TIP = "The montage to measure (never modified).";

		public static final String OUT = "Output folder (empty = PROJECT-lens beside the project)";
		public static final String OUT_TIP = "Where result.json, corrected.xml, report.html and the figures go. " +
			"A rerun replaces only files an earlier estimate wrote there and nobody changed since. Empty: a new " +
			"folder beside the project, named after it (project-lens, project-lens-2, ...).";

		public static final String TILES = "Tiles (first = fixed; empty = all)";
		public static final String TILES_TIP = "The patches to use, comma-separated, each a patch index in " +
			"document order within the layer, oid:N for the patch with that oid, or its image file name, e.g. " +
			"0,1,2,3 or oid:17,tile_r1_c2.tif; the first is held fixed. Empty: every patch of the layer.";

		public static final String LAYER = "Layer z (empty = first with two patches)";
		public static final String LAYER_TIP = "The layer's z (the nearest within 1e-6 relative). Empty: the " +
			"first layer with two or more patches.";

		public static final String NORM = "Descriptor distance threshold t (OpenCV units)";
		public static final String NORM_TIP = "A feature matches only when its descriptor is closer than this " +
			"(the method's t = 200).";

		public static final String WINDOW = "Matching window w (px)";
		public static final String WINDOW_TIP = "A feature of the other tile matches only within this many px of " +
			"the predicted position (the method's w = 10); at most half the tile.";

		public static final String ANALYSIS_WINDOW = "Matching window of the method's analyses (px)";
		public static final String ANALYSIS_WINDOW_TIP = "Window w of Figure 1 and Table 2 on the 4-way overlap " +
			"(the method's w = 59).";

		public static final String OFFSET_TOLERANCE = "Largest error of the project's offsets (px)";
		public static final String OFFSET_TOLERANCE_TIP = "How far the project's tile positions may be off; at " +
			"most 2000 px and half the tile. Raise it when a tile finds no reliable matches.";

		public static final String PRIOR = "Prior calibration (empty = none)";
		public static final String PRIOR_TIP = "An earlier calibration of this camera to update and check " +
			"(--prior): a render lens transform spec, a TrakEM2 NonLinearTransform data string file or an " +
			"earlier result.json. The verdict says prior_holds, drifted or prior_contradicted.";

		public static final String SWEEP_DX = "Offset sweep dx START:STOP:STEP (empty = none)";
		public static final String SWEEP_DX_TIP = "The method's sweep of the second tile's offset in x, e.g. " +
			"-50:50:5 (with sweepDy; at most 10000 cells).";

		public static final String SWEEP_DY = "Offset sweep dy START:STOP:STEP (empty = none)";
		public static final String SWEEP_DY_TIP = "... and in y, e.g. -10:10:5.";

		public static final String THREADS = "Threads (0 = all cores)";
		public static final String THREADS_TIP = "Threads for SIFT, matching and the fit; the result does not " +
			"depend on it.";
	}
}
