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
	 * literals (choices, min, max) to the one declaration.
	 */
	static <O> void assertParametersAreTheModels(final Class<?> command, final OptionSet<O> set, final String...
		fijiOnly)
	{
		final List<String> names = new ArrayList<>();
		for (final Field f : ModelParameters.fields(command, false)) {
			names.add(f.getName());
			if (Arrays.asList(fijiOnly).contains(f.getName())) continue;
			final OptionSpec<O> s = set.find(f.getName());
			assertNotNull(s, command.getSimpleName() + "." + f.getName() + " is no option of the model");
			final Parameter p = f.getAnnotation(Parameter.class);
			assertEquals(s.fijiLabel(), p.label(), f.getName() + " label");
			assertEquals(s.fijiTip(), p.description(), f.getName() + " tooltip");
			if (s.kind() == OptionSpec.Kind.WORD) assertEquals(s.words(), Arrays.asList(p.choices()), f.getName() +
				" choices");
			// threads' 0 is "all cores", which the option's setter resolves before its bounds are checked
			if (!p.min().isEmpty() && Double.isFinite(s.min()) && !s.name().equals("--threads")) assertTrue(Double.parseDouble(p.min()) >= s.min(), f
				.getName() + " min " + p.min() + " within the model's " + s.boundsText());
			if (Double.isFinite(s.max())) {
				assertTrue(!p.max().isEmpty(), f.getName() + " has the model's max " + s.max());
				assertTrue(Double.parseDouble(p.max()) <= s.max(), f.getName() + " max " + p.max() + " within " + s
					.boundsText());
			}
		}
		for (final OptionSpec<O> s : set.specs())
			if (s.fijiLabel() != null) assertTrue(names.contains(s.fijiName()), s.name() + " has a Fiji label but " +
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
