package org.overlaplens.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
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
		final FitOptions o = new FitOptions();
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
			final Verdict v = verdict(fit(s, 1.2e-8, 3000, ModelChoice.DIVISION, 5, 11), s.ids.size() + " tiles");
			assertEquals(Verdict.Decision.APPLY, v.decision, v.summary());
			// the size is the true field's, modulo affine (the fit is within its small uncertainty of it)
			final double truthMax = CorrectionUncertainty.affineFreeSize(truth)[1];
			assertEquals(truthMax, v.correctionMax, 0.1 * truthMax, v.summary());
			assertTrue(v.reasons.get(v.reasons.size() - 1).endsWith("significant"), v.reasons.toString());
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
			v.nextStep.matches(".*2 x 2 tiles, overlap 1\\d% in x and 1\\d% in y"), v.nextStep);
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

	@Test
	void aFamilyThatCannotRepresentTheFieldIsNamedAsBiased() {
		// a non-radial field (x gains a term in X^2, y one in X Y) that division cannot follow: its residual stays
		// far above the SIFT noise, which the uncertainty (a variance) does not see; the reason names it
		final SyntheticMatches s = SyntheticMatches.grid(W, 3, 3, 0.2);
		final double[] p = new double[2 * PolynomialModel.termCount(2)];
		p[0] = 0.01;
		p[3 + 1] = 0.01;
		final List<PointMatch> m = s.matches(new PolynomialModel(W, W, 2, p), 3000, 0.3, 0.03, 17);
		final FitOptions o = new FitOptions();
		o.folds = 0;
		final LensFit f = LensEstimator.estimate(m, s.sizes, s.perturbedOffsets(3, 1017), s.ids.get(0), o);
		final Verdict v = verdict(f, "division on a non-radial field");
		assertTrue(f.residualSigma > Verdict.MISFIT_FACTOR * Verdict.SIFT_NOISE_PX, "sigma " + f.residualSigma);
		assertTrue(v.reasons.stream().anyMatch(r -> r.contains("the division family may be biased")), v.reasons.toString());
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
