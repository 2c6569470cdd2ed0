package org.overlaplens.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.lang.reflect.Field;
import java.lang.reflect.Modifier;

import org.junit.jupiter.api.Test;
import org.overlaplens.OverlapLensException;
import org.overlaplens.fit.FitOptionSpecs;
import org.overlaplens.fit.FitOptions;
import org.overlaplens.fit.ModelChoice;
import org.overlaplens.fit.Objective;
import org.overlaplens.fit.Regularizer;
import org.overlaplens.model.TilePlacement;
import org.overlaplens.util.OptionSet;

import picocli.CommandLine;
import picocli.CommandLine.Command;

/** picocli's options made from an option set: here the fit's group, as estimate, fit and plan take it. */
class ModelOptionsTest {

	@Command(name = "t", modelTransformer = ModelOptions.class)
	static final class WithFitOptions implements ModelOptions.Source {
		final ModelOptions.Given<FitOptions> given = new ModelOptions.Given<>(OptionSet.of(FitOptions::new,
			FitOptionSpecs.ALL));

		@Override
		public ModelOptions.Given<?> given() {
			return given;
		}
	}

	static FitOptions parse(final String... args) {
		final WithFitOptions c = new WithFitOptions();
		new CommandLine(c).parseArgs(args);
		final FitOptions o = new FitOptions();
		o.threads = 3;
		c.given.into(o);
		return o;
	}

	/** Nothing on the command line: FitOptions' defaults, field by field (threads is not the fit's to set). */
	@Test
	void noArgumentsGiveFitOptionsDefaults() throws Exception {
		final FitOptions parsed = parse(), defaults = new FitOptions();
		for (final Field f : FitOptions.class.getFields()) {
			if (Modifier.isStatic(f.getModifiers()) || f.getName().equals("threads")) continue;
			assertEquals(f.get(defaults), f.get(parsed), f.getName());
		}
		assertEquals(3, parsed.threads);
	}

	@Test
	void smoothAndItsBendingWeightAreParsed() {
		final FitOptions o = parse("--model", "smooth", "--bending-lambda", "1e-3");
		assertSame(ModelChoice.SMOOTH, o.model);
		assertEquals(1e-3, o.bendingLambda);
		assertEquals(Double.NaN, parse("--model", "smooth").bendingLambda, "without it: chosen by cross-validation");
		// NaN is the inside's "by cross-validation": typed, it is refused rather than read as that
		assertEquals("--bending-lambda must be a finite number >= 0, not NaN", assertThrows(OverlapLensException.class,
			() -> parse("--model", "smooth", "--bending-lambda", "NaN")).getMessage());
	}

	@Test
	void wordsAndNumbersAreParsed() {
		final FitOptions o = parse("--model", "division2", "--objective", "paper", "--regularizer", "r4", "--lambda",
			"0.25", "--tile-model", "similarity", "--degree", "7", "--folds", "3", "--seed", "11");
		assertSame(ModelChoice.DIVISION2, o.model);
		assertSame(Objective.PAPER, o.objective);
		assertSame(Regularizer.R4, o.regularizer);
		assertEquals(0.25, o.lambda);
		assertSame(TilePlacement.SIMILARITY, o.tileModel);
		assertEquals(7, o.degree);
		assertEquals(3, o.folds);
		assertEquals(11, o.seed);
		final FitOptions upper = parse("--model", "Auto", "--objective", "PAPER", "--regularizer", "R4", "--tile-model",
			"Similarity");
		assertSame(ModelChoice.AUTO, upper.model, "a word in any case");
		assertSame(Objective.PAPER, upper.objective);
		assertSame(Regularizer.R4, upper.regularizer);
		assertSame(TilePlacement.SIMILARITY, upper.tileModel);
		assertEquals(true, parse("--tile-model", "AUTO").tileModelAuto);
		assertEquals("--objective 'lm': expected one of reprojection, paper", assertThrows(OverlapLensException.class,
			() -> parse("--objective", "lm")).getMessage());
	}
}
