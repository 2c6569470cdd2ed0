package org.overlaplens.cli;

import java.util.concurrent.Callable;

import org.overlaplens.pipeline.Progress;
import org.overlaplens.pipeline.SynthOptionSpecs;
import org.overlaplens.pipeline.SynthPipeline;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

@Command(name = "synth", mixinStandardHelpOptions = true, modelTransformer = ModelOptions.class,
	description = "Writes a synthetic montage with known distortion and offsets (tiles, TrakEM2 project, truth.json).")
public final class SynthCommand implements Callable<Integer>, ModelOptions.Source {

	@Mixin
	CommonOptions common;

	@Spec
	CommandSpec spec;

	/** Every option of synth: made from the options model, {@link SynthOptionSpecs#SET}. */
	final ModelOptions.Given<SynthPipeline.Options> given = new ModelOptions.Given<>(SynthOptionSpecs.SET);

	@Override
	public ModelOptions.Given<?> given() {
		return given;
	}

	@Override
	public Integer call() {
		// a line per tile written on stderr (at the report's scale a tile takes tens of seconds); stdout keeps the summary
		final SynthPipeline.Result r = SynthPipeline.run(given.into(new SynthPipeline.Options()), Progress.lines(spec
			.commandLine().getErr()));
		spec.commandLine().getOut().println("synth: " + r.summary());
		return 0;
	}
}
