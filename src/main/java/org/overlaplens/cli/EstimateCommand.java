package org.overlaplens.cli;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.Callable;

import org.overlaplens.pipeline.AllLayersEstimate;
import org.overlaplens.pipeline.EstimateOptionSpecs;
import org.overlaplens.pipeline.EstimateOptions;
import org.overlaplens.pipeline.EstimatePipeline;
import org.overlaplens.pipeline.EstimateResult;
import org.overlaplens.pipeline.Progress;
import org.overlaplens.pipeline.TileSelection;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

@Command(name = "estimate", mixinStandardHelpOptions = true, sortOptions = false, modelTransformer = ModelOptions.class,
	description = { "Estimates the lens distortion from the overlaps of a TrakEM2 project (or of render tile specs) and " +
		"writes the corrected project and a report.",
		"Outputs in DIR: result.json (with the verdict: apply, no_distortion or insufficient_data, also printed last), matches.csv (with each match's residual_px after the fit and inlier true/false), corrected.xml (the correction without its affine part, the tiles at their fitted " +
			"placements: it fits as written), render_transform.json (the correction as a render transform spec), " +
			"corrected_tiles.json (for render tile specs), report.html, patch_stats.csv, band_regression.csv, sweep.csv (when swept), figures (PNG), " +
			"run.json (timings)." })
public final class EstimateCommand implements Callable<Integer>, ModelOptions.Source {

	@Mixin
	CommonOptions common;

	@Spec
	CommandSpec spec;

	/** Every option of estimate but these two: made from the options model, {@link EstimateOptionSpecs#SET}. */
	final ModelOptions.Given<EstimateOptions> given = new ModelOptions.Given<>(EstimateOptionSpecs.SET);

	@Option(names = "--list-tiles", description = "Print the layer's patches (index, oid, file, position, size) and " +
		"the 2x2 block the method's analyses would use, then exit without estimating.")
	boolean listTiles;

	@Override
	public ModelOptions.Given<?> given() {
		return given;
	}

	@Override
	public Integer call() {
		if (listTiles) {
			final EstimateOptions o = given.into(new EstimateOptions());
			for (final String line : TileSelection.listing(o.project, o.layer)) spec.commandLine().getOut().println(line);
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
		if (!given.has("--out")) throw new ParameterException(spec.commandLine(), "Missing required option: '--out=DIR'");
		final EstimateOptions o = given.into(new EstimateOptions());
		o.validate();
		return o;
	}

	private List<String> commandLine() {
		final List<String> c = new ArrayList<>(Arrays.asList("java", "-jar", "overlap-lens.jar"));
		c.addAll(spec.commandLine().getParseResult().originalArgs());
		return c;
	}
}
