package org.overlaplens.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.concurrent.Callable;

import org.overlaplens.fit.FitOptions;
import org.overlaplens.pipeline.ApplyPipeline;
import org.overlaplens.pipeline.Progress;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

@Command(name = "apply", mixinStandardHelpOptions = true,
	description = { "Writes the lens correction of a result.json into every patch of a TrakEM2 project, without its " +
		"affine part (the pixel size is kept), and moves the tiles the estimate fitted to their fitted placements, so " +
		"the project fits as written (--keep-positions keeps yours).",
		"Also writes CORRECTED.render_transform.json (the same correction as a render transform spec) beside it." })
public final class ApplyCommand implements Callable<Integer> {

	@Mixin
	CommonOptions common;

	@Spec
	CommandSpec spec;

	@Parameters(index = "0", paramLabel = "PROJECT.xml", description = "The TrakEM2 project (.xml or .xml.gz); not modified.")
	Path project;

	@Option(names = "--model", required = true, paramLabel = "RESULT.json", description = "result.json of estimate or fit (its \"model\").")
	Path model;

	@Option(names = "--out", required = true, paramLabel = "CORRECTED.xml", description = "The corrected project (a new file; .gz to compress). Never an input (the project, a tile image, the model file).")
	Path out;

	@Option(names = "--force", description = "Replace CORRECTED.xml if it exists (an input is refused even so).")
	boolean force;

	@Option(names = "--replace", description = "Patches that already have a lens correction: swap it for this one, keeping their other transforms in order.")
	boolean replace;

	@Option(names = "--append", description = "Patches that already have a lens correction: add this one after it.")
	boolean append;

	@Option(names = "--keep-positions", description = "Keep the patches' positions instead of moving the tiles that " +
		"RESULT.json placed to its corrected_placements (for those who re-run the montage alignment anyway).")
	boolean keepPositions;

	@Option(names = "--force-size", description = "Also correct patches whose source size differs from the model's tile size.")
	boolean forceSize;

	@Option(names = "--per-layer", description = "RESULT.json is the pooled result of estimate --all-layers: the layers " +
		"its \"layers_differing\" names (their model differs from the others', see lens_by_layer.csv) get their own " +
		"model, layer-Z/result.json beside it; every other layer the pooled one.")
	boolean perLayer;

	@Option(names = "--allow-differing-layers", description = "RESULT.json is a pooled result whose \"layers_differing\" " +
		"names layers of PROJECT.xml: put the pooled model on them anyway (refused otherwise; --per-layer gives them " +
		"their own).")
	boolean allowDifferingLayers;

	@Option(names = "--degree", paramLabel = "D",
		description = "Degree of the NonLinearTransform fitted to the model (default: ${DEFAULT-VALUE}).")
	int degree = new FitOptions().degree;

	@Override
	public Integer call() {
		final PrintWriter log = spec.commandLine().getOut();
		final ApplyPipeline.Options o = new ApplyPipeline.Options();
		o.force = force;
		o.replace = replace;
		o.append = append;
		o.perLayer = perLayer;
		o.keepPositions = keepPositions;
		o.allowDifferingLayers = allowDifferingLayers;
		ApplyPipeline.run(project, model, out, forceSize, degree, o, Progress.lines(log));
		return 0;
	}
}
