package org.overlaplens.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.Test;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.RadialDivisionModel;

class CramerRaoTest {

	/** The bound scales with sigma, and the estimator's sd(K) over noise seeds lies within 2x of it. */
	@Test
	void estimatorComesCloseToTheBound() {
		final int w = 1024;
		final SyntheticMatches s = SyntheticMatches.report(w);
		final RadialDivisionModel truth = RadialDivisionModel.division(w, w, 1.2e-8, 530, 500);
		final List<PointMatch> exact = s.matches(truth, 600, 0, 0, 7);
		final double[] b1 = CramerRao.modelBound(exact, s.sizes, s.offsets, "T0", truth, 0.3);
		final double[] b2 = CramerRao.modelBound(exact, s.sizes, s.offsets, "T0", truth, 0.6);
		assertEquals(2 * b1[0], b2[0], 1e-9 * b2[0]);
		final FitOptions o = FitOptions.reportMethod();
		o.folds = 0;
		final int seeds = 12;
		double sum = 0, sum2 = 0;
		for (int seed = 0; seed < seeds; seed++) {
			final List<PointMatch> m = s.matches(truth, 600, 0.3, 0, 100 + seed);
			final double k = LensEstimator.estimate(m, s.sizes, s.perturbedOffsets(2, seed), "T0", o).modelValues[0];
			sum += k;
			sum2 += k * k;
		}
		final double mean = sum / seeds, sd = Math.sqrt((sum2 - seeds * mean * mean) / (seeds - 1));
		assertTrue(sd / b1[0] < 2, "sd(K) " + sd + " bound " + b1[0]);
		assertTrue(sd / b1[0] > 0.3, "sd(K) " + sd + " below the bound " + b1[0] + "?");
		assertEquals(1.2e-8, mean, 4 * b1[0]);
	}
}
