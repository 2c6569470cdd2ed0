package org.overlaplens.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;

import org.junit.jupiter.api.Test;
import org.overlaplens.OverlapLensException;
import org.overlaplens.model.LensFamily;
import org.overlaplens.model.TilePlacement;
import org.overlaplens.util.Choices;

class FitOptionsTest {

	/** The words of --model, --objective, --regularizer and --tile-model, as result.json and macros spell them. */
	@Test
	void choicesAreSpelledAsOnTheCommandLine() {
		assertEquals(Arrays.asList("division", "division2", "brown", "polynomial", "smooth", "auto"), Choices.labels(ModelChoice
			.values()));
		assertEquals(Arrays.asList("reprojection", "paper"), Choices.labels(Objective.values()));
		assertEquals(Arrays.asList("none", "r1", "r2", "r4"), Choices.labels(Regularizer.values()));
		assertEquals(Arrays.asList("translation", "rigid", "similarity", "affine"), Choices.labels(TilePlacement
			.values()));
		// eq. (4)-(6): R^sigma
		assertEquals(Arrays.asList(0, 1, 2, 4), Arrays.asList(Regularizer.NONE.sigma, Regularizer.R1.sigma,
			Regularizer.R2.sigma, Regularizer.R4.sigma));
		for (final ModelChoice m : ModelChoice.values())
			assertSame(m == ModelChoice.AUTO ? null : m == ModelChoice.SMOOTH ? LensFamily.POLYNOMIAL : LensFamily.find(m
				.toString()), m.family(), m.toString());
	}

	@Test
	void parseChoicesSetsTheEnumsAndRefusesUnknownWordsNamingTheOption() {
		final FitOptions o = new FitOptions();
		o.parseChoices("auto", "paper", "r2", "affine");
		assertSame(ModelChoice.AUTO, o.model);
		assertSame(Objective.PAPER, o.objective);
		assertSame(Regularizer.R2, o.regularizer);
		assertSame(TilePlacement.AFFINE, o.tileModel);
		assertFalse(o.tileModelAuto);
		o.parseChoices("division", "reprojection", "none", "auto");
		assertTrue(o.tileModelAuto, "--tile-model auto: chosen by the fit");
		assertEquals("auto", o.tileModelLabel());
		o.parseChoices("Division", "Paper", "R2", "Affine");
		assertSame(ModelChoice.DIVISION, o.model, "a word in any case");
		assertSame(TilePlacement.AFFINE, o.tileModel);
		final String[][] bad = { { "fisheye", "paper", "r2", "affine", "--model 'fisheye': expected one of division, " +
			"division2, brown, polynomial, smooth, auto" }, { "auto", "nm", "r2", "affine", "--objective 'nm': expected one of " +
				"reprojection, paper" }, { "auto", "paper", "r3", "affine", "--regularizer 'r3': expected one of none, " +
					"r1, r2, r4" }, { "auto", "paper", "r2", "warp", "--tile-model 'warp': expected one of translation, " +
						"rigid, similarity, affine, auto" } };
		for (final String[] b : bad) {
			final OverlapLensException e = assertThrows(OverlapLensException.class, () -> new FitOptions().parseChoices(
				b[0], b[1], b[2], b[3]));
			assertTrue(e.getMessage().startsWith(b[4]), e.getMessage());
		}
	}

	@Test
	void validateNamesTheOption() {
		new FitOptions().validate();
		final FitOptions f = new FitOptions();
		f.folds = 101;
		assertEquals("--folds must be 2..100, not 101", assertThrows(OverlapLensException.class, f::validate)
			.getMessage());
		final FitOptions l = new FitOptions();
		l.lambda = -1;
		assertTrue(assertThrows(OverlapLensException.class, l::validate).getMessage().startsWith("--lambda"));
		final FitOptions r = new FitOptions();
		r.regularizer = null;
		assertTrue(assertThrows(OverlapLensException.class, r::validate).getMessage().startsWith("--regularizer"));
	}

	@Test
	void validateRefusesANegativeBendingWeightAndSmoothWithAChosenPlacement() {
		final FitOptions b = new FitOptions();
		b.bendingLambda = -1e-3;
		assertTrue(assertThrows(OverlapLensException.class, b::validate).getMessage().startsWith("--bending-lambda"));
		b.bendingLambda = Double.NaN; // chosen by cross-validation
		b.validate();
		final FitOptions t = new FitOptions();
		t.parseChoices("smooth", "reprojection", "none", "auto");
		assertTrue(assertThrows(OverlapLensException.class, t::validate).getMessage().startsWith("--tile-model"));
	}

	/** Before any work (estimate runs SIFT first): what smooth cannot do, and a weight without smooth. */
	@Test
	void validateRefusesSmoothBelowDegreeThreeOrWithThePaperObjectiveAndAWeightWithoutSmooth() {
		final FitOptions d = new FitOptions();
		d.parseChoices("smooth", "reprojection", "none", "translation");
		d.degree = 2; // the order-3 penalty is all zeros on quadratics: its weight's unit would be infinite
		assertTrue(assertThrows(OverlapLensException.class, d::validate).getMessage().startsWith(
			"--model smooth needs --degree 3"));
		d.degree = 3;
		d.validate();
		d.parseChoices("smooth", "paper", "none", "translation");
		assertTrue(assertThrows(OverlapLensException.class, d::validate).getMessage().contains("reprojection objective"));
		final FitOptions w = new FitOptions();
		w.bendingLambda = 1e-3;
		assertTrue(assertThrows(OverlapLensException.class, w::validate).getMessage().startsWith(
			"--bending-lambda weighs --model smooth's penalty"));
	}

	/** Issue 25: the defaults are the measured best path, the method's own is one call (one option pair) away. */
	@Test
	void theDefaultsChooseModelAndPlacementAndTheReportMethodIsDivisionWithTranslation() {
		final FitOptions d = new FitOptions();
		assertSame(ModelChoice.AUTO, d.model);
		assertTrue(d.tileModelAuto);
		assertEquals("auto", d.tileModelLabel());
		d.validate();
		final FitOptions r = FitOptions.reportMethod();
		assertSame(ModelChoice.DIVISION, r.model);
		assertFalse(r.tileModelAuto);
		assertSame(TilePlacement.TRANSLATION, r.tileModel);
		r.objective = Objective.PAPER;
		r.validate();
		// the paper objective with the defaults' choice: refused before any work, naming the option and the way out
		d.objective = Objective.PAPER;
		final String m = assertThrows(OverlapLensException.class, d::validate).getMessage();
		assertTrue(m.startsWith("--objective paper") && m.contains("--model division --tile-model translation"), m);
		final FitOptions t = FitOptions.reportMethod();
		t.objective = Objective.PAPER;
		t.tileModelAuto = true;
		assertTrue(assertThrows(OverlapLensException.class, t::validate).getMessage().contains("--tile-model auto"));
	}

	@Test
	void copyIsIndependent() {
		final FitOptions o = new FitOptions();
		o.model = ModelChoice.BROWN;
		o.rejectSigma = 5.5;
		final FitOptions c = o.copy();
		assertNotSame(o, c);
		assertSame(ModelChoice.BROWN, c.model);
		assertEquals(5.5, c.rejectSigma);
		c.folds = 9;
		assertEquals(5, o.folds);
	}
}
