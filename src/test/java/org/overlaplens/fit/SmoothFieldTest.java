package org.overlaplens.fit;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.overlaplens.io.ResultJson;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.FieldError;
import org.overlaplens.model.PolynomialModel;
import org.overlaplens.model.RadialDivisionModel;

class SmoothFieldTest {

	static final int W = 768;

	/** LensEstimatorTest's cubic field, as a degree-4 polynomial; seen only in 20% strips of a 3 x 3 montage. */
	static PolynomialModel truth() {
		final PolynomialModel c = LensEstimatorTest.nonRadialTruth(W);
		final PolynomialModel id = PolynomialModel.identity(W, W, 4);
		final double[] p = new double[id.parameterCount()];
		final String[] names = id.parameterNames(), cn = c.parameterNames();
		for (int i = 0; i < names.length; i++) for (int j = 0; j < cn.length; j++) if (names[i].equals(cn[j]))
			p[i] = c.parameter(j);
		return (PolynomialModel) id.withParameters(p);
	}

	static final SyntheticMatches MONTAGE = SyntheticMatches.grid(W, 3, 3, 0.2);
	static final List<PointMatch> MATCHES = MONTAGE.matches(truth(), 500, 0.3, 0.02, 51);

	static LensFit fit(final ModelChoice model, final int degree, final double lambda, final int threads) {
		final FitOptions o = FitOptions.reportMethod();
		o.model = model;
		o.degree = degree;
		o.bendingLambda = lambda;
		o.folds = 0;
		o.threads = threads;
		return LensEstimator.estimate(MATCHES, MONTAGE.sizes, MONTAGE.perturbedOffsets(3, 2), MONTAGE.ids.get(0), o);
	}

	static double wholeTileError(final LensFit f) {
		return FieldError.of(f.model, truth(), W, W, CorrectionUncertainty.GRID).rms;
	}

	@Test
	void aZeroWeightIsTheFreePolynomialBitForBit() {
		final LensFit free = fit(ModelChoice.POLYNOMIAL, 4, Double.NaN, 1), zero = fit(ModelChoice.SMOOTH, 4, 0, 1);
		assertArrayEquals(free.modelValues, zero.modelValues, 0);
		assertEquals(free.after.rms, zero.after.rms, 0);
		assertEquals(free.correctionUncertainty.rms, zero.correctionUncertainty.rms, 0);
		assertEquals("polynomial", zero.model.type(), "apply and Fiji read it back as a polynomial");
		assertNull(free.bending);
		assertEquals(BendingPenalty.BY_OPTION, zero.bending.chosenBy);
	}

	@Test
	void aHugeWeightLeavesOnlyTheFieldsThePenaltyDoesNotSee() {
		final LensFit f = fit(ModelChoice.SMOOTH, 5, 1e8, 1);
		final int n = PolynomialModel.termCount(5), free = PolynomialModel.termCount(SmoothField.ORDER - 1);
		final double[] p = f.model.parameters();
		double big = 0, small = 0;
		for (int t = 0; t < n; t++) {
			final double v = Math.abs(p[t]) + Math.abs(p[t + n]);
			if (t < free) big = Math.max(big, v);
			else small = Math.max(small, v);
		}
		assertTrue(small < 1e-5 * big, "terms of degree >= " + SmoothField.ORDER + ": " + small + " vs " + big);
		// and the model's effective parameters are the null space's: 2 x (terms of degree 2 .. ORDER-1)
		assertEquals(2 * free, f.bending.effectiveModelParameters, 0.05);
	}

	@Test
	void theSmoothFieldBeatsTheFreePolynomialOfItsDegreeOverTheWholeTile() {
		final LensFit free = fit(ModelChoice.POLYNOMIAL, 5, Double.NaN, 1), smooth = fit(ModelChoice.SMOOTH, 5,
			Double.NaN, 1);
		final double ef = wholeTileError(free), es = wholeTileError(smooth);
		System.out.printf("SmoothFieldTest: %d matches; whole-tile error smooth %.4f px (lambda %.0e), free d=5 %.4f px, " +
			"free d=3 %.4f px%n", MATCHES.size(), es, smooth.bending.relative, ef, wholeTileError(fit(ModelChoice
				.POLYNOMIAL, 3, Double.NaN, 1)));
		assertTrue(es < 0.6 * ef, "smooth " + es + " px vs free " + ef + " px rms over the tile");
		assertEquals(BendingPenalty.BY_CV, smooth.bending.chosenBy);
		assertTrue(smooth.bending.relative > SmoothField.GRID[0], "a weight above the smallest: " + smooth.bending.relative);
		assertTrue(smooth.correctionUncertainty.rms < free.correctionUncertainty.rms);
		final Map<String, Object> root = ResultJson.build(smooth, null);
		final Map<?, ?> be = (Map<?, ?>) ((Map<?, ?>) root.get("model")).get("bending_energy");
		assertNotNull(be);
		assertEquals(smooth.bending.relative, be.get("lambda_relative"));
		assertEquals(SmoothField.GRID.length, ((List<?>) be.get("cross_validation")).size());
	}

	@Test
	void theChoiceOfTheWeightDoesNotDependOnTheThreadCount() {
		final LensFit one = fit(ModelChoice.SMOOTH, 3, Double.NaN, 1), two = fit(ModelChoice.SMOOTH, 3, Double.NaN, 2);
		assertArrayEquals(one.modelValues, two.modelValues, 0);
		assertArrayEquals(one.bending.cvRmsPx, two.bending.cvRmsPx, 0);
		assertEquals(one.bending.relative, two.bending.relative, 0);
		assertEquals(one.correctionUncertainty.max, two.correctionUncertainty.max, 0);
		assertEquals(one.correctionUncertainty.biasMax, two.correctionUncertainty.biasMax, 0);
	}

	/**
	 * Issue 28: on a strong lens (K = 3e-8 px^-2 on 1536 px tiles, 18 px over the tile) seen by a 2x2 montage's 10%
	 * strips, the penalty shrinks the lens's real cubic curvature; sigma^2 (J^T J + lambda B)^-1 alone stated 0.51 px
	 * max where the true error is 6.2 px (12 x). With the penalty's bias the stated uncertainty covers it at the
	 * verdict's 3 x.
	 */
	@Test
	void theStatedUncertaintyCoversThePenaltysBiasOnAStrongLens() {
		final int w = 1536;
		final SyntheticMatches s = SyntheticMatches.grid(w, 2, 2, 0.1);
		final RadialDivisionModel truth = RadialDivisionModel.division(w, w, 3e-8, 0.52 * w, 0.48 * w);
		final List<PointMatch> m = s.matches(truth, 1000, 0.3, 0, 1);
		final FitOptions o = FitOptions.reportMethod();
		o.model = ModelChoice.SMOOTH;
		o.folds = 0;
		o.threads = 1;
		final LensFit f = LensEstimator.estimate(m, s.sizes, s.perturbedOffsets(4, 1), s.ids.get(0), o);
		final FieldError e = FieldError.of(f.model, truth, w, w, CorrectionUncertainty.GRID);
		final CorrectionUncertainty u = f.correctionUncertainty;
		System.out.printf("SmoothFieldTest strong 2x2: true error %.3f px max, %.3f rms; stated %.3f max (standard " +
			"error %.3f, bias %.3f), %.3f rms; lambda %.0e%n", e.max, e.rms, u.max, u.seMax, u.biasMax, u.rms,
			f.bending.relative);
		assertTrue(e.max <= 3 * u.max, "true " + e.max + " px max vs 3 x the stated " + u.max);
		assertTrue(e.rms <= 3 * u.rms, "true " + e.rms + " px rms vs 3 x the stated " + u.rms);
		assertTrue(u.includesBias && u.biasMax > u.seMax, "the bias dominates here: " + u.biasMax + " vs " + u.seMax);
		assertEquals(u.rms * u.rms, u.seRms * u.seRms + u.biasRms * u.biasRms, 1e-9 * u.rms * u.rms);
		final Map<?, ?> json = (Map<?, ?>) ResultJson.build(f, null).get("correction_uncertainty_px");
		assertEquals(u.max, json.get("max"));
		assertEquals(u.biasMax, json.get("penalty_bias_max"));
		assertEquals(u.seMax, json.get("standard_error_max"));
	}

	@Test
	void aFreePolynomialStatesNoBias() {
		final LensFit free = fit(ModelChoice.POLYNOMIAL, 4, Double.NaN, 1);
		assertTrue(!free.correctionUncertainty.includesBias && free.correctionUncertainty.biasMax == 0);
		assertNull(((Map<?, ?>) ResultJson.build(free, null).get("correction_uncertainty_px")).get("penalty_bias_max"));
	}
}
