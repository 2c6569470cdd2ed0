package org.overlaplens.cli;

import java.util.concurrent.Callable;

import org.overlaplens.pipeline.AcquisitionPlan;
import org.overlaplens.pipeline.PlanOptionSpecs;
import org.overlaplens.pipeline.Progress;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

@Command(name = "plan", mixinStandardHelpOptions = true, sortOptions = false, modelTransformer = ModelOptions.class,
	description = { "Which acquisition pins the lens: for a few montages (2x2 @ 10% ... 4x4 @ 20%), the whole-tile " +
		"uncertainty the verdict would read, predicted from matches synthesised on that geometry (SIFT noise 0.3 px) " +
		"and fitted with estimate's options; also the verdict and the fit's actual error against the lens assumed.",
		"The lens: --lens FILE (a calibration, read as --prior reads one), --prior FILE (also fitted against) or the " +
			"division model --k K." })
public final class PlanCommand implements Callable<Integer>, ModelOptions.Source {

	@Mixin
	CommonOptions common;

	@Spec
	CommandSpec spec;

	/** Every option of plan: made from the options model, {@link PlanOptionSpecs#SET}. */
	final ModelOptions.Given<AcquisitionPlan.Options> given = new ModelOptions.Given<>(PlanOptionSpecs.SET);

	@Override
	public ModelOptions.Given<?> given() {
		return given;
	}

	@Override
	public Integer call() {
		final AcquisitionPlan.Options o = given.into(new AcquisitionPlan.Options());
		o.validate();
		spec.commandLine().getOut().println(AcquisitionPlan.HEADER);
		// a line per geometry fitted on stderr (each is a few fits); stdout keeps the table
		for (final AcquisitionPlan.Row r : AcquisitionPlan.run(o, Progress.lines(spec.commandLine().getErr()))) {
			spec.commandLine().getOut().println(r);
			spec.commandLine().getOut().flush();
		}
		return 0;
	}
}
