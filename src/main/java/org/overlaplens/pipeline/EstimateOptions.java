package org.overlaplens.pipeline;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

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
