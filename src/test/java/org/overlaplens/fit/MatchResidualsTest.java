package org.overlaplens.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.RadialDivisionModel;

class MatchResidualsTest {

	static final int W = 1024;

	/**
	 * The per-match columns of matches.csv agree with result.json: the inliers are as many as the fit's, their
	 * residuals summarise to its "after" rms, gross outliers are flagged out with large residuals, and an exact
	 * repeat has its first copy's residual but is not counted again.
	 */
	@Test
	void perMatchResidualsAndInliersAgreeWithTheFit() {
		final SyntheticMatches s = SyntheticMatches.report(W);
		final List<PointMatch> m = new ArrayList<>(s.matches(RadialDivisionModel.division(W, W, 1.2e-8, 530, 500), 1500,
			0.3, 0, 5));
		final int clean = m.size();
		// gross outliers: 30 px off
		for (int i = 0; i < 20; i++) {
			final PointMatch g = m.get(7 * i);
			m.add(new PointMatch(g.tileA, g.xa, g.ya, g.tileB, g.xb + 30, g.yb - 20));
		}
		final PointMatch first = m.get(3);
		final PointMatch repeat = new PointMatch(first.tileB, first.xb, first.yb, first.tileA, first.xa, first.ya);
		m.add(repeat);
		final LensFit f = LensEstimator.estimate(m, s.sizes, s.perturbedOffsets(2, 3), "T0", FitOptions.reportMethod());
		final MatchResiduals r = f.matchResiduals();
		int inliers = 0;
		final List<Double> kept = new ArrayList<>();
		for (final PointMatch p : m) if (r.inlier(p)) {
			inliers++;
			kept.add(r.residualPx(p));
		}
		assertEquals(f.inliers, inliers);
		double ss = 0;
		for (final double v : kept) ss += v * v;
		assertEquals(f.after.rms, Math.sqrt(ss / kept.size()), 1e-12);
		for (int i = clean; i < clean + 20; i++) {
			assertFalse(r.inlier(m.get(i)), "outlier " + i);
			assertTrue(r.residualPx(m.get(i)) > 10, "outlier residual " + r.residualPx(m.get(i)));
		}
		assertTrue(r.inlier(first));
		assertFalse(r.inlier(repeat), "a repeat is counted once");
		assertEquals(r.residualPx(first), r.residualPx(repeat));
		assertTrue(Double.isNaN(r.residualPx(new PointMatch("T0", 1, 1, "T1", 2, 2))), "not a fitted match");
	}

	/** --model auto keeps the chosen family's residuals (the fit is copied with its candidates). */
	@Test
	void autoKeepsTheChosenFamilysResiduals() {
		final SyntheticMatches s = SyntheticMatches.report(W);
		final List<PointMatch> m = s.matches(RadialDivisionModel.division(W, W, 1.2e-8, 530, 500), 800, 0.3, 0.02, 9);
		final FitOptions o = FitOptions.reportMethod();
		o.model = ModelChoice.AUTO;
		o.folds = 3;
		final LensFit f = LensEstimator.estimate(m, s.sizes, s.offsets, "T0", o);
		int inliers = 0;
		for (final PointMatch p : m) if (f.matchResiduals().inlier(p)) inliers++;
		assertEquals(f.inliers, inliers);
	}
}
