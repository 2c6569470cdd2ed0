package org.overlaplens.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.overlaplens.io.ResultJson;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.PolynomialModel;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.util.Json;

class VerdictTest {

	static final int W = 1024;

	private static LensFit fit(final SyntheticMatches s, final double k, final double density, final ModelChoice family,
		final int degree, final long seed)
	{
		final RadialDivisionModel truth = RadialDivisionModel.division(W, W, k, 530, 495);
		final List<PointMatch> m = s.matches(truth, density, 0.3, 0.03, seed);
		final FitOptions o = FitOptions.reportMethod();
		o.model = family;
		o.degree = degree;
		o.folds = 0; // the verdict does not use the held-out residual
		return LensEstimator.estimate(m, s.sizes, s.perturbedOffsets(3, seed + 1000), s.ids.get(0), o);
	}

	private static Verdict verdict(final LensFit f, final String label) {
		final Verdict v = Verdict.of(f);
		System.out.println("VerdictTest " + label + ": " + v.summary().replace('\n', ' ') + " [max " + v.correctionMax +
			", uncertainty max " + f.correctionUncertainty.max + ", inliers " + f.inliers + "]");
		return v;
	}

	@Test
	void aDistortedMontageIsApplied() {
		final RadialDivisionModel truth = RadialDivisionModel.division(W, W, 1.2e-8, 530, 495);
		for (final SyntheticMatches s : List.of(SyntheticMatches.grid(W, 3, 3, 0.2), SyntheticMatches.report(W))) {
			final LensFit f = fit(s, 1.2e-8, 3000, ModelChoice.DIVISION, 5, 11);
			final Verdict v = verdict(f, s.ids.size() + " tiles");
			assertEquals(Verdict.Decision.APPLY, v.decision, v.summary());
			// the size is the true field's, modulo affine (the fit is within its small uncertainty of it)
			final double truthMax = CorrectionUncertainty.affineFreeSize(truth)[1];
			assertEquals(truthMax, v.correctionMax, 0.1 * truthMax, v.summary());
			// issue 29: the ratio correction / uncertainty and the uncertainty itself, not "3 x its uncertainty"
			final String last = v.reasons.get(v.reasons.size() - 1);
			final double ratio = v.correctionMax / f.correctionUncertainty.max;
			assertTrue(last.contains(String.format(java.util.Locale.ROOT, "%.0f x its uncertainty %.3f px max", ratio,
				f.correctionUncertainty.max)) && last.endsWith("significant (3 x or more)"), last);
			// the next step names what exists: the written file and the real command, never an "overlaplens" command
			assertTrue(v.nextStep.contains("open corrected.xml in TrakEM2") && v.nextStep.contains(
				"java -jar target/overlap-lens.jar apply PROJECT.xml --model result.json --out CORRECTED.xml") && !v.nextStep
					.contains("overlaplens apply"), v.nextStep);
		}
	}

	@Test
	void aMontageWithoutDistortionNeedsNoCorrection() {
		for (final SyntheticMatches s : List.of(SyntheticMatches.grid(W, 3, 3, 0.2), SyntheticMatches.report(W))) {
			final Verdict v = verdict(fit(s, 0, 3000, ModelChoice.DIVISION, 5, 12), "K = 0, " + s.ids.size() + " tiles");
			assertEquals(Verdict.Decision.NO_DISTORTION, v.decision, v.summary());
			assertTrue(v.nextStep.startsWith("no correction needed"), v.nextStep);
		}
	}

	@Test
	void aThinOverlapCannotPinADegreeFivePolynomial() {
		// two tiles side by side, 20% overlap: the interior and the far side of each tile are never observed
		final SyntheticMatches s = new SyntheticMatches(W, W).tile("A", 0, 0).tile("B", 0.8 * W, 2.5);
		final Verdict v = verdict(fit(s, 1.2e-8, 3000, ModelChoice.POLYNOMIAL, 3, 13), "2 tiles, polynomial d=3");
		assertEquals(Verdict.Decision.INSUFFICIENT_DATA, v.decision, v.summary());
		// it names what would pin the field, and the geometry the data had
		assertTrue(v.nextStep.contains("3x3 montage") && v.nextStep.contains(">= 20% overlap"), v.nextStep);
		assertTrue(v.nextStep.contains("2 x 1 tiles, overlap 20% in x"), v.nextStep);
		// and the command that predicts other acquisitions (issue 30 item 4)
		assertTrue(v.nextStep.contains("java -jar target/overlap-lens.jar plan --tile-size " + W + "," + W), v.nextStep);
	}

	@Test
	void theReportsGeometryCannotPinADegreeFivePolynomial() {
		// issue 15: the report's 2x2 with 10% overlap fits a degree-5 polynomial as well as division in the
		// overlaps; over the tile it is several px uncertain, and the verdict says so
		final Verdict v = verdict(fit(SyntheticMatches.report(W), 1.2e-8, 3000, ModelChoice.POLYNOMIAL, 5, 16),
			"2x2, polynomial d=5");
		assertEquals(Verdict.Decision.INSUFFICIENT_DATA, v.decision, v.summary());
		// the overlaps from the fitted offsets (a polynomial's own shift moves them a little)
		assertTrue(v.nextStep.contains("3x3 montage") && v.nextStep.contains("--model division") &&
			v.nextStep.matches(".*2 x 2 tiles, overlap 1\\d% in x and 1\\d% in y(; .*)?"), v.nextStep);
	}

	@Test
	void tooFewMatchesAreInsufficient() {
		final SyntheticMatches s = SyntheticMatches.report(W);
		final LensFit f = fit(s, 1.2e-8, 60, ModelChoice.DIVISION, 5, 14);
		final Verdict v = verdict(f, "few matches");
		assertTrue(f.inliers < Verdict.MIN_INLIERS, f.inliers + " inliers");
		assertEquals(Verdict.Decision.INSUFFICIENT_DATA, v.decision, v.summary());
		assertTrue(v.reasons.get(0).startsWith("too few inliers: " + f.inliers), v.reasons.toString());
		// division is already the simplest family: no advice to fit a simpler one
		assertTrue(v.nextStep.contains("more matches") && !v.nextStep.contains("simpler"), v.nextStep);
	}

	/** Division on a non-radial field (x gains a term in X^2, y one in X Y): far above the SIFT noise. */
	private static LensFit divisionOnANonRadialField() {
		final SyntheticMatches s = SyntheticMatches.grid(W, 3, 3, 0.2);
		final double[] p = new double[2 * PolynomialModel.termCount(2)];
		p[0] = 0.01;
		p[3 + 1] = 0.01;
		final List<PointMatch> m = s.matches(new PolynomialModel(W, W, 2, p), 3000, 0.3, 0.03, 17);
		final FitOptions o = FitOptions.reportMethod();
		o.folds = 0;
		return LensEstimator.estimate(m, s.sizes, s.perturbedOffsets(3, 1017), s.ids.get(0), o);
	}

	@Test
	void aFamilyThatCannotRepresentTheFieldIsAMisfitNotApplied() {
		// its residual stays far above the SIFT noise, which the uncertainty (a variance) does not see: issue 25
		// item 3, never "apply" for a correction the result's own evidence says is biased
		final LensFit f = divisionOnANonRadialField();
		final Verdict v = verdict(f, "division on a non-radial field");
		assertTrue(f.residualSigma > Verdict.MISFIT_FACTOR * Verdict.SIFT_NOISE_PX, "sigma " + f.residualSigma);
		assertEquals(Verdict.Decision.MISFIT, v.decision, v.summary());
		assertTrue(v.reasons.get(0).contains("the division family is biased"), v.reasons.toString());
		// (under auto the rule is relative, see underAutoAMisfitNamesTheCandidateThatFitsAndNeverSaysTryAuto and
		// BenchFieldsTest on real fields)
		// a named model: the next step is the defaults, which compare the families
		assertTrue(v.nextStep.contains("--model auto --tile-model auto"), v.nextStep);
	}

	/** A record of the choice as ModelSelection writes it: the chosen entry (index 0) and one other. */
	private static LensFit chosenWith(final LensFit f, final ModelChoiceRecord.Entry other, final double otherSigma,
		final double differsMax, final boolean equally)
	{
		final ModelChoiceRecord.Entry chosen = new ModelChoiceRecord.Entry(f.model.type(), 0, "translation", 11, 0.5,
			f.correctionUncertainty.rms, 1, 0.5, true, null);
		chosen.sigmaPx = f.residualSigma;
		chosen.differsRmsPx = 0;
		chosen.differsMaxPx = 0;
		chosen.fitsOverlapsEqually = true;
		other.sigmaPx = otherSigma;
		other.differsMaxPx = differsMax;
		other.differsRmsPx = differsMax / 2;
		other.fitsOverlapsEqually = equally;
		final ModelChoiceRecord.Stage stage = new ModelChoiceRecord.Stage(List.of(chosen, other), 0, 1, "test");
		return f.withChoice(f.candidates, new ModelChoiceRecord(3, 9, null, stage));
	}

	@Test
	void underAutoAMisfitNamesTheCandidateThatFitsAndNeverSaysTryAuto() {
		final LensFit f = divisionOnANonRadialField();
		final ModelChoiceRecord.Entry poly = new ModelChoiceRecord.Entry("polynomial", 2, "translation", 28, 0.3, 0.01,
			1, 0.3, false, null);
		final Verdict v = verdict(chosenWith(f, poly, 0.3, 0.1, false), "auto chose division, polynomial d=2 fits");
		assertEquals(Verdict.Decision.MISFIT, v.decision, v.summary());
		assertTrue(v.reasons.get(0).contains("polynomial d=2 with translation tiles fits to 0.300 px (2.7 x closer)"), v.reasons
			.toString());
		assertTrue(v.nextStep.contains("--model polynomial --degree 2 --tile-model translation"), v.nextStep);
		assertTrue(!v.summary().contains("try --model auto") && !v.summary().contains("--model auto --tile-model"),
			v.summary());
		// the candidate that fits but is not pinned over the tile: the next step is the data that would pin it
		final ModelChoiceRecord.Entry refused = new ModelChoiceRecord.Entry("polynomial", 5, "translation", 50, 0.3, 2, 1,
			3, false, "its uncertainty over the tile, 2.000 px rms, is above 0.5 px");
		final Verdict r = verdict(chosenWith(f, refused, 0.3, 5, true), "auto chose division, an unpinned one fits");
		assertEquals(Verdict.Decision.MISFIT, r.decision, r.summary());
		assertTrue(r.nextStep.contains("is not pinned over the tile") && r.nextStep.contains("more matches per overlap"),
			r.nextStep);
		// every candidate as far from the noise: no misfit decision, a reason (the matches may be the problem)
		final ModelChoiceRecord.Entry asBad = new ModelChoiceRecord.Entry("brown", 0, "translation", 12, 0.5, 0.01, 1, 0.5,
			true, null);
		final Verdict b = verdict(chosenWith(f, asBad, 0.9 * f.residualSigma, 0.01, true), "no candidate fits closer");
		assertTrue(b.decision != Verdict.Decision.MISFIT, b.summary());
		assertTrue(b.reasons.stream().anyMatch(x -> x.contains("no candidate fits much closer")), b.reasons.toString());
	}

	/**
	 * Issue 25 item 3: the uncertainty includes the model choice. A candidate that fits the overlaps as well but
	 * corrects the interior otherwise sets a floor under the stated uncertainty, and can take "apply" away.
	 */
	@Test
	void aCandidateThatFitsAsWellButDisagreesOverTheTileIsAFloorForTheUncertainty() {
		final LensFit f = fit(SyntheticMatches.grid(W, 3, 3, 0.2), 1.2e-8, 3000, ModelChoice.DIVISION, 5, 11);
		final Verdict alone = Verdict.of(f);
		assertEquals(Verdict.Decision.APPLY, alone.decision, alone.summary());
		final double c = alone.correctionMax;
		// a sibling that fits as well and differs by a third of the correction: 3 x that is the whole correction
		final ModelChoiceRecord.Entry sibling = new ModelChoiceRecord.Entry("division2", 0, "translation", 12, 0.42, 0.01,
			1, 0.42, true, null);
		final Verdict v = verdict(chosenWith(f, sibling, f.residualSigma, c / 3, true), "a sibling differs by c / 3");
		assertEquals(Verdict.Decision.INSUFFICIENT_DATA, v.decision, v.summary());
		assertTrue(v.reasons.get(0).contains(String.format(java.util.Locale.ROOT, "its uncertainty %.3f px max (the " +
			"model choice: division2 with translation tiles fits the overlaps as well", c / 3)), v.reasons.toString());
		// the same sibling where it does not fit the overlaps as well, or is refused: the fit's own uncertainty
		assertEquals(Verdict.Decision.APPLY, Verdict.of(chosenWith(f, sibling, f.residualSigma, c / 3, false)).decision);
		final ModelChoiceRecord.Entry refused = new ModelChoiceRecord.Entry("division2", 0, "translation", 12, 0.42, 1,
			1, 0.42, true, "uncertain");
		assertEquals(Verdict.Decision.APPLY, Verdict.of(chosenWith(f, refused, f.residualSigma, c / 3, true)).decision);
	}

	@SuppressWarnings("unchecked")
	@Test
	void resultJsonCarriesTheVerdict() throws Exception {
		final LensFit f = fit(SyntheticMatches.report(W), 1.2e-8, 1500, ModelChoice.DIVISION, 5, 15);
		final Map<String, Object> root = (Map<String, Object>) Json.parse(Json.write(ResultJson.build(f, null)));
		final Map<String, Object> v = (Map<String, Object>) root.get("verdict");
		final Verdict expected = Verdict.of(f);
		assertEquals(expected.decision.label, v.get("decision"));
		assertEquals(expected.reasons, v.get("reasons"));
		assertEquals(expected.nextStep, v.get("next_step"));
		assertEquals(expected.correctionMax, (Double) v.get("correction_max_px"), 0);
		assertTrue((Double) v.get("correction_rms_px") < (Double) v.get("correction_max_px"), v.toString());
	}
}
