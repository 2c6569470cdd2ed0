package org.overlaplens.fiji;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import org.overlaplens.util.OptionSet;
import org.overlaplens.util.OptionSpec;
import org.scijava.ItemVisibility;
import org.scijava.command.CommandInfo;
import org.scijava.module.ModuleItem;

/**
 * For the Fiji commands' tests: a command's parameters against its option set (fiji.ModelParameters). SciJava
 * reads labels and tooltips from annotations, so each command names the spec class's Fiji constants; this holds
 * every visible parameter to an option with its label and tooltip, and every option with a Fiji label to a
 * parameter.
 */
final class ParametersOfTheModel {

	private ParametersOfTheModel() {}

	/** @param notInFiji options with a Fiji label that this command has no parameter for (shared specs) */
	static <O> void assertHeldTo(final CommandInfo info, final OptionSet<O> set, final String... notInFiji) {
		assertNotNull(info, "discovered through the annotation index");
		final List<String> missing = new ArrayList<>();
		for (final OptionSpec<O> s : set.specs())
			if (s.fijiLabel() != null && info.getInput(s.fijiName()) == null && !Arrays.asList(notInFiji).contains(s
				.name())) missing.add(s.name());
		assertEquals(new ArrayList<String>(), missing, "options with a Fiji label but no parameter");
		for (final ModuleItem<?> in : info.inputs()) {
			if (in.getVisibility() == ItemVisibility.MESSAGE || in.getName().matches("context|status|log|ui|tasks"))
				continue;
			final OptionSpec<O> s = set.find(in.getName());
			assertNotNull(s, "parameter " + in.getName() + " is no option");
			assertEquals(s.fijiLabel(), in.getLabel(), in.getName() + "'s label");
			assertEquals(s.fijiTip(), in.getDescription(), in.getName() + "'s tooltip");
		}
	}
}
