package org.overlaplens.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.Callable;

import org.overlaplens.fit.Verdict;
import org.overlaplens.pipeline.AllLayersEstimate;
import org.overlaplens.pipeline.EstimateOptions;
import org.overlaplens.pipeline.EstimatePipeline;
import org.overlaplens.pipeline.EstimateResult;
import org.overlaplens.pipeline.Progress;
import org.overlaplens.pipeline.SweepRange;
import org.overlaplens.pipeline.TileSelection;
import org.overlaplens.sift.FeatureSource;
import org.overlaplens.util.Choices;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

@Command(name = "estimate", mixinStandardHelpOptions = true, sortOptions = false,
	description = { "Estimates the lens distortion from the overlaps of a TrakEM2 project (or of render tile specs) and " +
		"writes the corrected project and a report.",
		"Outputs in DIR: result.json (with the verdict: apply, no_distortion or insufficient_data, also printed last), matches.csv (with each match's residual_px after the fit and inlier true/false), corrected.xml (the correction without its affine part, the tiles at their fitted " +
			"placements: it fits as written), render_transform.json (the correction as a render transform spec), " +
			"corrected_tiles.json (for render tile specs), report.html, patch_stats.csv, band_regression.csv, sweep.csv (when swept), figures (PNG), " +
			"run.json (timings)." })
public final class EstimateCommand implements Callable<Integer> {

	/** Where every default shown by --help comes from. */
	static final EstimateOptions DEFAULTS = new EstimateOptions();

	@Mixin
	CommonOptions common;

	@Spec
	CommandSpec spec;

	@Parameters(index = "0", paramLabel = "PROJECT.xml", description = "TrakEM2 project (.xml or .xml.gz), or render " +
		"tile specs (.json: an array of tile specs or render's resolved tiles; one layer per z; file: image URLs).")
	Path project;

	@Option(names = "--out", paramLabel = "DIR", description = "Output folder (required unless --list-tiles). A " +
		"rerun replaces only files an earlier estimate wrote there and nobody changed since " +
		"(DIR/.overlaplens-outputs.json); any other file of an output name makes it refuse.")
	Path out;

	@Option(names = "--tiles", split = ",", paramLabel = "T", description = "The patches to use, each a patch index " +
		"in document order within the layer (0 = first t2_patch), oid:N (the patch's oid) or its image file name; " +
		"the first is the fixed tile. --list-tiles shows them. Default: all patches of the layer.")
	List<String> tiles;

	@Option(names = "--list-tiles", description = "Print the layer's patches (index, oid, file, position, size) and " +
		"the 2x2 block the method's analyses would use, then exit without estimating.")
	boolean listTiles;

	@Option(names = "--layer", paramLabel = "Z", description = "The layer's z (the nearest within 1e-6 relative). " +
		"Default: the first layer with two or more patches.")
	Double layer;

	@Option(names = "--all-layers", description = "Every layer with two or more patches into DIR/layer-Z/ (the " +
		"outputs of --layer Z), then one model pooled over them (one camera) in DIR: result.json, matches.csv, " +
		"lens_by_layer.csv and .png; layers whose model differs from the others' are left out of the pool (apply " +
		"--per-layer gives them their own). Excludes --layer, --tiles and the sweep.")
	boolean allLayers = DEFAULTS.allLayers;

	@Option(names = "--norm", paramLabel = "T", description = "Descriptor L2 distance threshold, OpenCV units " +
		"(default: ${DEFAULT-VALUE}, the report's t).")
	double norm = DEFAULTS.norm;

	@Option(names = "--window", paramLabel = "W", description = "Matching window in px for the fit (default: " +
		"${DEFAULT-VALUE}).")
	double window = DEFAULTS.window;

	@Option(names = "--analysis-window", paramLabel = "W", description = "Matching window in px for Figure 1 and " +
		"Table 2 (default: ${DEFAULT-VALUE}, as in the report).")
	double analysisWindow = DEFAULTS.analysisWindow;

	@Option(names = "--offset-tolerance", paramLabel = "PX", description = "Largest error of the project's offsets " +
		"to correct before matching, at most 2000 and half the tile (default: ${DEFAULT-VALUE}).")
	double offsetTolerance = DEFAULTS.offsetTolerance;

	@Option(names = "--strict", description = "Refuse a tile that overlaps no other tile; without it such a tile " +
		"is left out with a warning naming it.")
	boolean strict = DEFAULTS.strict;

	@Mixin
	FitArguments fitArguments;

	@Option(names = "--sweep-dx", paramLabel = "A:B:S", description = "The report's offset sweep of the second " +
		"tile's origin in x, e.g. -50:50:5 (at most 10000 cells in all).")
	String sweepDx;

	@Option(names = "--sweep-dy", paramLabel = "A:B:S", description = "... and in y, e.g. -10:10:5.")
	String sweepDy;

	@Option(names = "--upsample", description = "Double each overlap first (OpenCV's SIFT does by default): more, " +
		"finer features on small or low-contrast tiles (up to about 2048 px); about 4x the SIFT time and memory.")
	boolean upsample = DEFAULTS.sift.upsample;

	@Option(names = "--contrast-threshold", paramLabel = "C", description = "SIFT's contrast threshold on [0,1] " +
		"intensities, OpenCV's convention; lower finds more features in flat, low-contrast images (default: " +
		"${DEFAULT-VALUE}).")
	double contrastThreshold = DEFAULTS.sift.contrastThreshold;

	@Option(names = "--features", paramLabel = "F", description = "overlaplens|mpicbg: whose SIFT finds the " +
		"features; mpicbg: mpicbg's FloatArray2DSIFT (TrakEM2's; Fiji ships it, elsewhere it must be on the class " +
		"path), at full resolution, its own thresholds and orientations; same matching, fit and verdict " +
		"(default: ${DEFAULT-VALUE}).")
	String features = DEFAULTS.sift.features.toString();

	@Option(names = "--threads", paramLabel = "N", description = "Threads; 0 or absent: all cores. Results do not " +
		"depend on it.")
	Integer threads;

	@Override
	public Integer call() {
		if (listTiles) {
			for (final String line : TileSelection.listing(project, layer)) spec.commandLine().getOut().println(line);
			return 0;
		}
		final EstimateOptions o = options();
		o.commandLine = commandLine();
		if (o.allLayers) {
			final AllLayersEstimate.Result p = new AllLayersEstimate(o, Progress.console(spec.commandLine().getOut()))
				.run();
			spec.commandLine().getOut().println("layers: " + p.layers.size() + ", pooled model: " + p.resultFile
				.toAbsolutePath());
			spec.commandLine().getOut().println(p.verdictSummary());
			return 0;
		}
		final EstimateResult r = new EstimatePipeline(o, Progress.console(spec.commandLine().getOut())).run();
		spec.commandLine().getOut().println("report: " + r.report().toAbsolutePath());
		spec.commandLine().getOut().println(org.overlaplens.fit.PriorVerdict.summary(r.fit()));
		return 0;
	}

	/** The parsed options, checked; also for commands that run estimate elsewhere (the Spark job in spark/). */
	public EstimateOptions options() {
		final EstimateOptions o = new EstimateOptions();
		o.project = project;
		if (out == null) throw new ParameterException(spec.commandLine(), "Missing required option: '--out=DIR'");
		o.outDir = out;
		o.selectTiles(tiles);
		o.layer = layer;
		o.allLayers = allLayers;
		o.norm = norm;
		o.window = window;
		o.analysisWindow = analysisWindow;
		o.offsetTolerance = offsetTolerance;
		o.strict = strict;
		fitArguments.into(o.fit);
		o.sift.upsample = upsample;
		o.sift.contrastThreshold = contrastThreshold;
		o.sift.features = Choices.parse("--features", features, FeatureSource.values());
		if (sweepDx != null) o.sweepDx = SweepRange.parse("--sweep-dx", sweepDx);
		if (sweepDy != null) o.sweepDy = SweepRange.parse("--sweep-dy", sweepDy);
		o.threads = CommonOptions.threads(threads);
		o.validate();
		return o;
	}

	private List<String> commandLine() {
		final List<String> c = new ArrayList<>(Arrays.asList("java", "-jar", "overlap-lens.jar"));
		c.addAll(spec.commandLine().getParseResult().originalArgs());
		return c;
	}
}
