package org.overlaplens.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.overlaplens.io.ResultJson;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.FieldError;
import org.overlaplens.model.LensModel;
import org.overlaplens.model.LensPrior;
import org.overlaplens.model.PriorDeviationModel;
import org.overlaplens.model.RadialDivisionModel;

/** --prior (issue 30): the update of an earlier calibration on the method's 2 x 2 @ 10% and its verdict. */
class PriorFitTest {

	static final int W = 768;
	/** A barrel field of about 2 px at the corners, its centre off the middle. */
	static final double K = 6e-9 * Math.pow(2048.0 / W, 2);
	static final LensModel TRUTH = RadialDivisionModel.exact(W, W, K, 0.5 * W + 20, 0.5 * W - 15);
	static final SyntheticMatches MONTAGE = SyntheticMatches.grid(W, 2, 2, 0.1);
	static final List<PointMatch> MATCHES = MONTAGE.matches(TRUTH, 500, 0.3, 0.02, 7);

	static LensFit fit(final LensModel prior) {
		final FitOptions o = new FitOptions();
		o.prior = new LensPrior("prior.json", "result", prior, W, W, 5);
		o.folds = 0;
		return LensEstimator.estimate(MATCHES, MONTAGE.sizes, MONTAGE.perturbedOffsets(3, 2), MONTAGE.ids.get(0), o);
	}

	static double error(final org.overlaplens.model.PointMap m) {
		return FieldError.of(m, TRUTH, W, W, CorrectionUncertainty.GRID).rms;
	}

	@Test
	void theTruePriorHoldsAndIsWrittenUnchanged() {
		final LensFit f = fit(TRUTH);
		assertEquals(PriorVerdict.HOLDS, PriorVerdict.of(f).decision, PriorVerdict.summary(f));
		assertTrue(f.prior().unchanged);
		final PriorDeviationModel m = (PriorDeviationModel) f.model;
		assertEquals(0, FieldError.of(m, m.prior(), W, W).max, 1e-9, "the prior itself");
		assertTrue(error(f.model) < 0.01, "the polynomial of the prior: " + error(f.model));
		assertEquals("polynomial", f.model.type());
		@SuppressWarnings("unchecked")
		final Map<String, Object> prior = (Map<String, Object>) ResultJson.build(f, null).get("prior");
		assertEquals("prior.json", prior.get("source"));
		assertEquals("result", prior.get("kind"));
	}

	@Test
	void aDriftedPriorIsUpdatedTowardsTheTruth() {
		// the radial term 15% weaker: the lens drifted
		final LensModel drifted = RadialDivisionModel.exact(W, W, 0.85 * K, 0.5 * W + 20, 0.5 * W - 15);
		final LensFit f = fit(drifted);
		final double before = error(drifted), after = error(f.model);
		assertEquals(PriorVerdict.DRIFTED, PriorVerdict.of(f).decision, PriorVerdict.summary(f));
		assertTrue(after < 0.9 * before, "updated " + after + " px, prior alone " + before + " px");
		assertTrue(f.prior().deviation[1] > 0.1);
	}

	@Test
	void anotherCamerasPriorNeverHolds() {
		// pincushion, elsewhere: not this lens
		final LensModel other = RadialDivisionModel.exact(W, W, -K, 0.5 * W - 60, 0.5 * W + 40);
		final LensFit f = fit(other);
		final String d = PriorVerdict.of(f).decision;
		assertEquals(PriorVerdict.CONTRADICTED, d, PriorVerdict.summary(f));
		assertNotEquals(PriorVerdict.HOLDS, d);
	}

	@Test
	void withoutAPriorTheVerdictIsTodays() {
		final FitOptions o = new FitOptions();
		o.folds = 0;
		final LensFit f = LensEstimator.estimate(MATCHES, MONTAGE.sizes, MONTAGE.perturbedOffsets(3, 2), MONTAGE.ids.get(0), o);
		assertEquals(Verdict.of(f).toJson(), PriorVerdict.json(f));
		assertEquals(null, ResultJson.build(f, null).get("prior"));
	}
}
