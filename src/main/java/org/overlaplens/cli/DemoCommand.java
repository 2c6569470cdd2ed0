package org.overlaplens.cli;

import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.concurrent.Callable;

import org.overlaplens.fit.Verdict;
import org.overlaplens.pipeline.DemoPipeline;
import org.overlaplens.pipeline.EstimateResult;
import org.overlaplens.pipeline.Progress;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

@Command(name = "demo", mixinStandardHelpOptions = true, description = { "Makes a small synthetic montage with " +
	"known distortion (DIR/montage) and runs estimate on it (DIR/estimate).",
	"Prints where report.html is, how close the estimate came to the truth, and the verdict last." })
public final class DemoCommand implements Callable<Integer> {

	@Mixin
	CommonOptions common;

	@Spec
	CommandSpec spec;

	@Option(names = "--out", paramLabel = "DIR", defaultValue = "overlap-lens-demo", description = "Output folder " +
		"(default: ${DEFAULT-VALUE}).")
	Path out = Paths.get("overlap-lens-demo");

	@Option(names = "--threads", paramLabel = "N", description = "Threads; 0 or absent: all cores.")
	Integer threads;

	@Override
	public Integer call() {
		final EstimateResult r = DemoPipeline.run(out, CommonOptions.threads(threads), Progress.console(spec
			.commandLine().getOut()));
		spec.commandLine().getOut().println("report: " + r.report().toAbsolutePath());
		// last, as estimate prints it
		spec.commandLine().getOut().println(Verdict.of(r.fit()).summary());
		return 0;
	}
}
