package org.overlaplens.cli;

import java.util.concurrent.Callable;

import org.overlaplens.fit.LensFit;
import org.overlaplens.pipeline.FitPipeline;
import org.overlaplens.pipeline.FitPipelineOptionSpecs;
import org.overlaplens.pipeline.Progress;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

@Command(name = "fit", mixinStandardHelpOptions = true, sortOptions = false, modelTransformer = ModelOptions.class,
	description = { "Fits a distortion model to correspondences measured by other tools (matches.csv).",
		"Outputs in DIR: result.json (with the verdict, also printed last), render_transform.json (the correction as a render transform spec), sweep.csv " +
			"and sweep.png (when swept)." })
public final class FitCommand implements Callable<Integer>, ModelOptions.Source {

	@Mixin
	CommonOptions common;

	@Spec
	CommandSpec spec;

	/** Every option of fit: made from the options model, {@link FitPipelineOptionSpecs#SET}. */
	final ModelOptions.Given<FitPipeline.Options> given = new ModelOptions.Given<>(FitPipelineOptionSpecs.SET);

	@Override
	public ModelOptions.Given<?> given() {
		return given;
	}

	@Override
	public Integer call() {
		final FitPipeline.Options o = given.into(new FitPipeline.Options());
		final LensFit fit = FitPipeline.run(o, Progress.lines(spec.commandLine().getErr()));
		spec.commandLine().getOut().println(String.format(java.util.Locale.ROOT,
			"%s model: residual rms %.3f -> %.3f px (held-out %s), %d of %d matches inliers; %s", fit.model.type(),
			fit.before.rms, fit.after.rms, fit.heldout == null ? "n/a" : String.format(java.util.Locale.ROOT, "%.3f px",
				fit.heldout.rms), fit.inliers, fit.total, o.out.resolve("result.json")));
		for (final String warn : fit.warnings) spec.commandLine().getErr().println("warning: " + warn);
		spec.commandLine().getOut().println(org.overlaplens.fit.PriorVerdict.summary(fit));
		return 0;
	}
}
