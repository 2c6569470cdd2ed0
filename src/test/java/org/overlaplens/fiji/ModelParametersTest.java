package org.overlaplens.fiji;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.lang.reflect.Field;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.overlaplens.pipeline.EstimateOptionSpecs;
import org.overlaplens.pipeline.EstimateOptions;
import org.overlaplens.util.OptionSet;
import org.overlaplens.util.OptionSpec;
import org.scijava.plugin.Parameter;

class ModelParametersTest {

	/**
	 * Every parameter of {@code command} is an option of {@code set} and its annotation says what the option
	 * declares: label and tooltip (the model's constants), choices (its words), bounds within the model's; and
	 * every option with a Fiji label is a parameter. SciJava's annotations take only constants, so this holds the
	 * literals (choices, min, max) to the one declaration. The Fiji commands' tests use this.
	 *
	 * @param exempt a parameter that is Fiji's own, or an option with a Fiji label this command has no parameter
	 *        for (a shared spec)
	 */
	static <O> void assertParametersAreTheModels(final Class<?> command, final OptionSet<O> set, final String...
		exempt)
	{
		final List<String> fijiOnly = Arrays.asList(exempt);
		final List<String> names = new ArrayList<>();
		for (final Field f : ModelParameters.fields(command, false)) {
			names.add(f.getName());
			if (fijiOnly.contains(f.getName())) continue;
			final OptionSpec<O> s = set.find(f.getName());
			assertNotNull(s, command.getSimpleName() + "." + f.getName() + " is no option of the model");
			final Parameter p = f.getAnnotation(Parameter.class);
			assertEquals(s.fijiLabel(), p.label(), f.getName() + " label");
			assertEquals(s.fijiTip(), p.description(), f.getName() + " tooltip");
			if (s.kind() == OptionSpec.Kind.WORD) assertEquals(s.words(), Arrays.asList(p.choices()), f.getName() +
				" choices");
			// a dialog's 0 below a positive bound means "not given" (threads: all cores; synth's tileHeight: square)
			final boolean zeroIsUnset = "0".equals(p.min()) && s.min() > 0;
			if (!p.min().isEmpty() && Double.isFinite(s.min()) && !zeroIsUnset) assertTrue(Double.parseDouble(p.min()) >= s.min(), f
				.getName() + " min " + p.min() + " within the model's " + s.boundsText());
			final boolean numeric = f.getType().isPrimitive() && f.getType() != boolean.class;
			if (numeric && Double.isFinite(s.max())) {
				assertTrue(!p.max().isEmpty(), f.getName() + " has the model's max " + s.max());
				assertTrue(Double.parseDouble(p.max()) <= s.max(), f.getName() + " max " + p.max() + " within " + s
					.boundsText());
			}
		}
		for (final OptionSpec<O> s : set.specs())
			if (s.fijiLabel() != null && !fijiOnly.contains(s.name())) assertTrue(names.contains(s.fijiName()), s.name() +
				" has a Fiji label but " +
				command.getSimpleName() + " no parameter " + s.fijiName());
	}

	@Test
	void estimatesParametersAreTheOptionsModels() {
		assertParametersAreTheModels(EstimateLensDistortionCommand.class, EstimateOptionSpecs.SET);
	}

	/** The check fails on an annotation that says something else than the model (here: a label of its own). */
	@Test
	void theCheckSeesALabelOfItsOwn() {
		final AssertionError e = org.junit.jupiter.api.Assertions.assertThrows(AssertionError.class,
			() -> assertParametersAreTheModels(OwnLabel.class, EstimateOptionSpecs.SET));
		assertTrue(e.getMessage().contains("norm label"), e.getMessage());
	}

	static final class OwnLabel {
		@Parameter(label = "Norm", description = EstimateOptionSpecs.Fiji.NORM_TIP, min = "1", max = "10000")
		double norm = 200;
	}

	/** Fields into options by name (an empty text leaves the default), and the macro line in the dialog's order. */
	@Test
	void fieldsGoIntoTheOptionsAndTheMacroLine() {
		final Fields f = new Fields();
		final EstimateOptions o = ModelParameters.into(f, EstimateOptionSpecs.SET, new EstimateOptions());
		assertEquals(150, o.norm);
		assertEquals(null, o.layer, "empty: the default");
		assertEquals("all", o.toMap().get("tiles"));
		assertEquals(new File("/p.xml").toPath(), o.project);
		assertEquals("run(\"X...\", \"project=[" + new File("/p.xml").getAbsolutePath() + "] layer=[] norm=150 " +
			"model=division upsample=true threads=2\");", ModelParameters.macroLine(f, "X...", EstimateOptionSpecs.SET));
	}

	static final class Fields {
		@Parameter
		File project = new File("/p.xml");
		@Parameter
		String layer = "";
		@Parameter
		double norm = 150;
		@Parameter
		String model = "division";
		@Parameter
		boolean upsample = true;
		@Parameter
		int threads = 2;
	}
}
