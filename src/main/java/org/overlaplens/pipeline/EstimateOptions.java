package org.overlaplens.pipeline;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.overlaplens.OverlapLensException;
import org.overlaplens.fit.FitOptions;
import org.overlaplens.model.TilePlacement;

/**
 * Every option of {@code estimate} (../shared/spec/cli.md), with the defaults the command line and the Fiji
 * command share. Field names are the option names in camel case.
 */
public final class EstimateOptions {

	public Path project;
	public Path outDir;
	/** Patch indices in document order within the layer; the first is the fixed tile. Null = all. */
	public int[] tiles;
	/** The layer's z; null = the first layer with at least two patches. */
	public Double layer;
	/** Descriptor L2 distance threshold t, OpenCV units (the report's t = 200). */
	public double norm = 200;
	/** Matching window w in px for the fit (the report's w = 10). */
	public double window = 10;
	/** Matching window for the report's analyses (Figure 1, Table 2; the report's w = 59). */
	public double analysisWindow = 59;
	/** Largest error of the project's offsets that the translation pre-estimate must tolerate, px. */
	public double offsetTolerance = 50;
	public String model = "division";
	public String objective = "reprojection";
	public String regularizer = "none";
	public double lambda = 1;
	public String tileModel = "translation";
	public int degree = 5;
	public int folds = 5;
	public long seed = 1;
	public SweepRange sweepDx, sweepDy;
	public int threads = Runtime.getRuntime().availableProcessors();
	/** The command that reproduces this run, for the report. */
	public List<String> commandLine = new ArrayList<>();

	/** Most cells of an offset sweep (the report's sweep has 105); each cell is a full fit. */
	public static final int MAX_SWEEP_CELLS = 10_000;
	/** Most folds of the held-out validation; each fold is a full fit. */
	public static final int MAX_FOLDS = 100;
	/** Largest offset tolerance in px (the pre-estimate's vote histogram has (2 t + 1)^2 cells). */
	public static final double MAX_OFFSET_TOLERANCE = 2000;

	/**
	 * Refuses options out of their range with one line naming the option, before any work: the command line,
	 * the Fiji command and the Spark job all pass through here (EstimatePipeline.run calls it).
	 */
	public void validate() {
		positive("--norm", norm, 1e4);
		positive("--window", window, 1e4);
		positive("--analysis-window", analysisWindow, 1e4);
		positive("--offset-tolerance", offsetTolerance, MAX_OFFSET_TOLERANCE);
		validateFit(model, objective, regularizer, lambda, folds);
		oneOf("--tile-model", tileModel, "translation", "rigid", "similarity", "affine");
		if (degree < 1 || degree > 9) throw new OverlapLensException("--degree must be 1..9, not " + degree);
		if (threads < 1 || threads > 1024) throw new OverlapLensException("--threads must be 1..1024, not " + threads);
		if (layer != null && !Double.isFinite(layer)) throw new OverlapLensException("--layer must be a finite z");
		if (tiles != null) {
			final java.util.Set<Integer> seen = new java.util.HashSet<>();
			for (final int t : tiles) {
				if (!seen.add(t)) throw new OverlapLensException("--tiles lists index " + t + " twice");
			}
		}
		if ((sweepDx == null) != (sweepDy == null)) throw new OverlapLensException("--sweep-dx and --sweep-dy go together");
		if (sweepDx != null) checkSweep(sweepDx, sweepDy);
	}

	/** The fit's options that estimate and fit share, checked the same way for both. */
	static void validateFit(final String model, final String objective, final String regularizer, final double lambda,
		final int folds)
	{
		oneOf("--model", model, "division", "division2", "brown", "polynomial", "auto");
		oneOf("--objective", objective, "reprojection", "paper");
		oneOf("--regularizer", regularizer, "none", "r1", "r2", "r4");
		if (!(lambda >= 0) || !Double.isFinite(lambda))
			throw new OverlapLensException("--lambda must be a finite number >= 0, not " + lambda);
		if (folds < 2 || folds > MAX_FOLDS)
			throw new OverlapLensException("--folds must be 2.." + MAX_FOLDS + ", not " + folds);
	}

	/** Options bounded by the tile size, once the project is read. */
	public void validateAgainst(final int tileWidth, final int tileHeight) {
		final double half = 0.5 * Math.min(tileWidth, tileHeight);
		if (offsetTolerance > half) throw new OverlapLensException(String.format(java.util.Locale.ROOT,
			"--offset-tolerance %s px is more than half the %d x %d px tile; at most %s", EstimatePipeline.fmt(
				offsetTolerance), tileWidth, tileHeight, EstimatePipeline.fmt(Math.floor(half))));
		if (Math.max(window, analysisWindow) > half) throw new OverlapLensException(String.format(java.util.Locale.ROOT,
			"--window/--analysis-window %s px is more than half the %d x %d px tile", EstimatePipeline.fmt(Math.max(
				window, analysisWindow)), tileWidth, tileHeight));
	}

	/** An offset sweep of at most {@link #MAX_SWEEP_CELLS} cells (shared with {@code fit}). */
	public static void checkSweep(final SweepRange dx, final SweepRange dy) {
		final double cells = dx.count() * dy.count();
		if (!(cells <= MAX_SWEEP_CELLS)) throw new OverlapLensException(String.format(java.util.Locale.ROOT,
			"--sweep-dx %s --sweep-dy %s has %.3g cells, at most %d (each is a fit): use a coarser step", dx, dy, cells,
			MAX_SWEEP_CELLS));
	}

	private static void positive(final String name, final double v, final double max) {
		if (!(v > 0) || !Double.isFinite(v)) throw new OverlapLensException(name + " must be a positive number");
		if (v > max) throw new OverlapLensException(name + " " + EstimatePipeline.fmt(v) + " is too large (at most " +
			EstimatePipeline.fmt(max) + ")");
	}

	private static void oneOf(final String name, final String v, final String... allowed) {
		for (final String a : allowed) if (a.equals(v)) return;
		throw new OverlapLensException(name + " '" + v + "': expected one of " + String.join(", ", allowed));
	}

	/** The fit's share of the options. */
	public FitOptions fitOptions() {
		final FitOptions f = new FitOptions();
		f.model = model;
		f.objective = objective;
		f.regularizer = regularizer;
		f.lambda = lambda;
		f.tileModel = TilePlacement.parse(tileModel);
		f.degree = degree;
		f.folds = folds;
		f.seed = seed;
		f.threads = threads;
		return f;
	}

	/** An independent copy (the same options for another output folder or layer). */
	public EstimateOptions copy() {
		final EstimateOptions o = this;
		final EstimateOptions c = new EstimateOptions();
		c.project = o.project;
		c.outDir = o.outDir;
		c.tiles = o.tiles == null ? null : o.tiles.clone();
		c.layer = o.layer;
		c.norm = o.norm;
		c.window = o.window;
		c.analysisWindow = o.analysisWindow;
		c.offsetTolerance = o.offsetTolerance;
		c.model = o.model;
		c.objective = o.objective;
		c.regularizer = o.regularizer;
		c.lambda = o.lambda;
		c.tileModel = o.tileModel;
		c.degree = o.degree;
		c.folds = o.folds;
		c.seed = o.seed;
		c.sweepDx = o.sweepDx;
		c.sweepDy = o.sweepDy;
		c.threads = o.threads;
		c.commandLine = new ArrayList<>(o.commandLine);
		return c;
	}

	/** The options as recorded in result.json and the report (no paths that vary between machines). */
	public Map<String, Object> toMap() {
		final Map<String, Object> m = new LinkedHashMap<>();
		m.put("tiles", tiles == null ? "all" : java.util.Arrays.toString(tiles));
		m.put("layer", layer == null ? "first with two or more patches" : layer);
		m.put("norm", norm);
		m.put("window", window);
		m.put("analysis_window", analysisWindow);
		m.put("offset_tolerance", offsetTolerance);
		m.put("model", model);
		m.put("objective", objective);
		m.put("regularizer", regularizer);
		m.put("lambda", lambda);
		m.put("tile_model", tileModel);
		m.put("degree", degree);
		m.put("folds", folds);
		m.put("seed", seed);
		m.put("sweep_dx", sweepDx == null ? null : sweepDx.toString());
		m.put("sweep_dy", sweepDy == null ? null : sweepDy.toString());
		return m;
	}
}
