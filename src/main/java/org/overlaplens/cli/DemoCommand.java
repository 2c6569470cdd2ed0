package org.overlaplens.cli;

import java.util.concurrent.Callable;

import org.overlaplens.fit.Verdict;
import org.overlaplens.pipeline.DemoOptionSpecs;
import org.overlaplens.pipeline.DemoPipeline;
import org.overlaplens.pipeline.EstimateResult;
import org.overlaplens.pipeline.Progress;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

@Command(name = "demo", mixinStandardHelpOptions = true, modelTransformer = ModelOptions.class, description = {
	"Makes a small synthetic montage with known distortion (DIR/montage) and runs estimate on it (DIR/estimate).",
	"Prints where report.html is, how close the estimate came to the truth, and the verdict last." })
public final class DemoCommand implements Callable<Integer>, ModelOptions.Source {

	@Mixin
	CommonOptions common;

	@Spec
	CommandSpec spec;

	/** Every option of demo: made from the options model, {@link DemoOptionSpecs#SET}. */
	final ModelOptions.Given<DemoPipeline.Options> given = new ModelOptions.Given<>(DemoOptionSpecs.SET);

	@Override
	public ModelOptions.Given<?> given() {
		return given;
	}

	@Override
	public Integer call() {
		final EstimateResult r = DemoPipeline.run(given.into(new DemoPipeline.Options()), Progress.console(spec
			.commandLine().getOut()));
		spec.commandLine().getOut().println("report: " + r.report().toAbsolutePath());
		// last, as estimate prints it
		spec.commandLine().getOut().println(Verdict.of(r.fit()).summary());
		return 0;
	}
}
