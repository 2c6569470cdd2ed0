package org.overlaplens.pipeline;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;

import org.overlaplens.OverlapLensException;
import org.overlaplens.fit.FitOptions;
import org.overlaplens.match.WindowMatcher;
import org.overlaplens.sift.FeatureSource;
import org.overlaplens.sift.MpicbgSift;
import org.overlaplens.sift.SiftParameters;
import org.overlaplens.util.NumberText;

/**
 * Every option of {@code estimate}, the one place their defaults and bounds are declared: the command
 * line, the Fiji command and the Spark job start from {@code new EstimateOptions()} and end in
 * {@link #validate()}. Field names are the option names in camel case; the fit's options are {@link #fit},
 * SIFT's (not on the command line) {@link #sift}.
 */
public final class EstimateOptions implements Cloneable {

	public Path project;
	public Path outDir;
	/** Patch indices in document order within the layer; the first is the fixed tile. Null = all. */
	public int[] tiles;
	/**
	 * {@code --tiles} as written when it names patches by oid ({@code oid:N}) or image file name (indices may be
	 * among them); resolved against the layer by TileSelection. Null: {@link #tiles}.
	 */
	public List<String> tileNames;

	/**
	 * {@code --tiles} (or Fiji's {@code tiles}) as the user wrote it: plain indices go to {@link #tiles},
	 * anything naming a patch (oid:N, a file name, a title) to {@link #tileNames}. Null or empty: all tiles.
	 */
	public void selectTiles(final List<String> specs) {
		tiles = null;
		tileNames = null;
		if (specs == null || specs.isEmpty()) return;
		boolean indices = true;
		for (final String t : specs) indices &= t.trim().matches("-?[0-9]{1,9}");
		if (indices) tiles = specs.stream().mapToInt(t -> Integer.parseInt(t.trim())).toArray();
		else tileNames = new ArrayList<>(specs);
	}
	/** The layer's z; null = the first layer with at least two patches. */
	public Double layer;
	/**
	 * Every layer with two or more patches into DIR/layer-Z/, and one model pooled over them in DIR
	 * ({@link AllLayersEstimate}); excludes {@link #layer}, {@link #tiles} and the sweep.
	 */
	public boolean allLayers = false;
	/** Descriptor L2 distance threshold t, OpenCV units (the report's t = 200). */
	public double norm = WindowMatcher.DEFAULT_NORM;
	/** Matching window w in px for the fit (the report's w = 10). */
	public double window = WindowMatcher.DEFAULT_WINDOW;
	/** Matching window for the report's analyses (Figure 1, Table 2; the report's w = 59). */
	public double analysisWindow = 59;
	/** Largest error of the project's offsets that the translation pre-estimate must tolerate, px. */
	public double offsetTolerance = 50;
	/** Refuse a tile that overlaps no other instead of leaving it out with a warning. */
	public boolean strict = false;
	/** Model, objective, regulariser, lambda, tile model, degree, folds, seed. */
	public FitOptions fit = new FitOptions();
	public SiftParameters sift = new SiftParameters();
	public SweepRange sweepDx, sweepDy;
	public int threads = Runtime.getRuntime().availableProcessors();
	/** The command that reproduces this run, for the report. */
	public List<String> commandLine = new ArrayList<>();

	/** Most cells of an offset sweep (the report's sweep has 105); each cell is a full fit. */
	public static final int MAX_SWEEP_CELLS = 10_000;
	/** Most folds of the held-out validation; each fold is a full fit. */
	public static final int MAX_FOLDS = FitOptions.MAX_FOLDS;
	/** Largest offset tolerance in px (the pre-estimate's vote histogram has (2 t + 1)^2 cells). */
	public static final double MAX_OFFSET_TOLERANCE = 2000;
	public static final int MAX_THREADS = 1024;

	/**
	 * Refuses options out of their range with one line naming the option as the command line spells it,
	 * before any work: the command line, the Fiji command and the Spark job all pass through here
	 * (EstimatePipeline.run calls it).
	 */
	public void validate() {
		if (fit == null) throw new OverlapLensException("estimate needs the fit's options");
		if (sift == null) throw new OverlapLensException("estimate needs SIFT parameters");
		EstimateOptionSpecs.SET.check(this);
		fit.validate();
		if (layer != null && !Double.isFinite(layer)) throw OverlapLensException.badOption("--layer must be a finite z");
		if (allLayers && layer != null) throw OverlapLensException.badOption("--all-layers and --layer exclude each other");
		if (allLayers && (tiles != null || tileNames != null)) throw OverlapLensException.badOption(
			"--all-layers uses all patches of each layer; drop --tiles");
		if (allLayers && (sweepDx != null || sweepDy != null)) throw OverlapLensException.badOption(
			"--all-layers does not sweep; sweep one layer with --layer");
		if (tiles != null) {
			final Set<Integer> seen = new HashSet<>();
			for (final int t : tiles) {
				if (!seen.add(t)) throw OverlapLensException.badOption("--tiles lists index " + t + " twice");
			}
		}
		if ((sweepDx == null) != (sweepDy == null)) throw OverlapLensException.badOption("--sweep-dx and --sweep-dy go together");
		if (sweepDx != null) checkSweep(sweepDx, sweepDy);
		sift.validate();
		if (sift.features == FeatureSource.MPICBG) MpicbgSift.require();
	}

	/**
	 * The smallest tile side estimate takes: SIFT's first octaves and its 16 x 16 sample descriptor window need
	 * room (the tests' smallest real montages have 48 px tiles).
	 */
	public static final int MIN_TILE_SIDE = 32;

	/** Options bounded by the tile size, once the project is read. */
	public void validateAgainst(final int tileWidth, final int tileHeight) {
		final double half = 0.5 * Math.min(tileWidth, tileHeight);
		// the default is not the user's choice: say so rather than blame an option never given
		final boolean byDefault = offsetTolerance == new EstimateOptions().offsetTolerance;
		if (offsetTolerance > half) throw new OverlapLensException(String.format(Locale.ROOT,
			"--offset-tolerance %s px%s is more than half the %d x %d px tile; give --offset-tolerance %s or less",
			NumberText.asTyped(offsetTolerance), byDefault ? " (the default)" : "", tileWidth, tileHeight,
			NumberText.asTyped(Math.floor(half))));
		if (Math.max(window, analysisWindow) > half) throw new OverlapLensException(String.format(Locale.ROOT,
			"--window/--analysis-window %s px is more than half the %d x %d px tile", NumberText.asTyped(Math.max(
				window, analysisWindow)), tileWidth, tileHeight));
	}

	/** An offset sweep of at most {@link #MAX_SWEEP_CELLS} cells (shared with {@code fit}). */
	public static void checkSweep(final SweepRange dx, final SweepRange dy) {
		final double cells = dx.count() * dy.count();
		if (!(cells <= MAX_SWEEP_CELLS)) throw new OverlapLensException(String.format(Locale.ROOT,
			"--sweep-dx %s --sweep-dy %s has %.3g cells, at most %d (each is a fit): use a coarser step", dx, dy, cells,
			MAX_SWEEP_CELLS));
	}

	/** The fit's share of the options, with estimate's thread count. */
	public FitOptions fitOptions() {
		final FitOptions f = fit.copy();
		f.threads = threads;
		return f;
	}

	/** An independent copy (the same options for another output folder or layer). */
	public EstimateOptions copy() {
		final EstimateOptions c;
		try {
			c = (EstimateOptions) clone();
		}
		catch (final CloneNotSupportedException e) {
			throw new AssertionError(e);
		}
		// the rest are values or immutable (Path, Double, SweepRange)
		c.tiles = tiles == null ? null : tiles.clone();
		c.tileNames = tileNames == null ? null : new ArrayList<>(tileNames);
		c.fit = fit == null ? null : fit.copy();
		c.sift = sift == null ? null : sift.copy();
		c.commandLine = commandLine == null ? null : new ArrayList<>(commandLine);
		return c;
	}

	/** The options as recorded in result.json and the report (no paths that vary between machines). */
	public Map<String, Object> toMap() {
		return EstimateOptionSpecs.SET.toMap(this);
	}
}
