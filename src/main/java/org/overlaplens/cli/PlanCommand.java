package org.overlaplens.cli;

import java.util.concurrent.Callable;

import org.overlaplens.OverlapLensException;
import org.overlaplens.pipeline.AcquisitionPlan;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

@Command(name = "plan", mixinStandardHelpOptions = true,
	description = { "Which acquisition pins the lens: for a few montages (2x2 @ 10% ... 4x4 @ 20%), the whole-tile " +
		"uncertainty the verdict would read, predicted from matches synthesised on that geometry (SIFT noise 0.3 px) " +
		"and fitted with estimate's options; also the verdict and the fit's actual error against the lens assumed.",
		"The lens: --lens FILE (a calibration, read as --prior reads one), --prior FILE (also fitted against) or the " +
			"division model --k K." })
public final class PlanCommand implements Callable<Integer> {

	@Mixin
	CommonOptions common;

	@Spec
	CommandSpec spec;

	@Option(names = "--tile-size", required = true, paramLabel = "W,H", description = "Tile size in pixels.")
	String tileSize;

	@Option(names = "--k", paramLabel = "K", description = "Division model K in px^-2 (default: synth's, the report's " +
		"relative distortion for the tile width).")
	Double k;

	@Option(names = "--lens", paramLabel = "FILE", description = "The lens to synthesise the matches through, read as " +
		"--prior reads a calibration (default: the prior's, else the division model of --k); the fit uses --prior only " +
		"when given.")
	String lens;

	@Option(names = "--density", paramLabel = "N", description = "Matches per Mpx^2 of overlap (default: " +
		"${DEFAULT-VALUE}, synth's EM texture at 640x540 px).")
	double density = new AcquisitionPlan.Options().density;

	@Mixin
	FitArguments fitArguments;

	@Override
	public Integer call() {
		final AcquisitionPlan.Options o = new AcquisitionPlan.Options();
		final int[] size = FitCommand.tileSize(tileSize);
		o.width = size[0];
		o.height = size[1];
		fitArguments.into(o.fit);
		o.fit.validate();
		o.prior = o.fit.prior;
		if (lens != null) o.lens = org.overlaplens.pipeline.PriorFile.read(lens);
		if (k != null && (o.prior != null || o.lens != null)) throw OverlapLensException.badOption("--k and " + (lens !=
			null ? "--lens" : "--prior") + " exclude each other (the calibration is the lens)");
		if (k != null) o.k = k;
		o.density = density;
		spec.commandLine().getOut().println(AcquisitionPlan.HEADER);
		for (final AcquisitionPlan.Row r : AcquisitionPlan.run(o)) {
			spec.commandLine().getOut().println(r);
			spec.commandLine().getOut().flush();
		}
		return 0;
	}
}
