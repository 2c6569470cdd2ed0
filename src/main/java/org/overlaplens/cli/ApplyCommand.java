package org.overlaplens.cli;

import java.util.concurrent.Callable;

import org.overlaplens.pipeline.ApplyOptionSpecs;
import org.overlaplens.pipeline.ApplyPipeline;
import org.overlaplens.pipeline.Progress;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Spec;

@Command(name = "apply", mixinStandardHelpOptions = true, modelTransformer = ModelOptions.class,
	description = { "Writes the lens correction of a result.json into every patch of a TrakEM2 project, without its " +
		"affine part (the pixel size is kept), and moves the tiles the estimate fitted to their fitted placements, so " +
		"the project fits as written (--keep-positions keeps yours).",
		"Also writes CORRECTED.render_transform.json (the same correction as a render transform spec) beside it." })
public final class ApplyCommand implements Callable<Integer>, ModelOptions.Source {

	@Mixin
	CommonOptions common;

	@Spec
	CommandSpec spec;

	/** Every option of apply: made from the options model, {@link ApplyOptionSpecs#SET}. */
	final ModelOptions.Given<ApplyPipeline.Options> given = new ModelOptions.Given<>(ApplyOptionSpecs.SET);

	@Override
	public ModelOptions.Given<?> given() {
		return given;
	}

	@Override
	public Integer call() {
		ApplyPipeline.run(given.into(new ApplyPipeline.Options()), Progress.lines(spec.commandLine().getOut()));
		return 0;
	}
}
