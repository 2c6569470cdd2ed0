package org.overlaplens.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.RadialDivisionModel;

/** The report's section 4.2 finding, reproduced: unregularised D collapses, R2 keeps the centre. */
class MeanDistanceMinimizerTest {

	static final int W = 2048;

	/** The report's setting 1 (T0, T1: a tall overlap) with T1's fixed offset a few px off. */
	static MeanDistanceObjective settingOne(final String regularizer) {
		final SyntheticMatches s = new SyntheticMatches(W, W).tile("T0", 0, 0).tile("T1", 11081.8 / 6, -10.1 / 6);
		final RadialDivisionModel truth = RadialDivisionModel.division(W, W, 3e-9, 1060, 990);
		final List<PointMatch> m = s.matches(truth, 2000, 0.3, 0, 1);
		final Map<String, double[]> off = new LinkedHashMap<>(s.offsets);
		off.put("T1", new double[] { s.offsets.get("T1")[0] + 5, s.offsets.get("T1")[1] - 3 });
		final FitOptions o = FitOptions.reportMethod();
		o.regularizer = org.overlaplens.util.Choices.parse("--regularizer", regularizer, Regularizer.values());
		return SweepObjective.of(m, s.sizes, off, "T0", o);
	}

	@Test
	void withoutARegulariserTheCentreRunsAwayAndDShrinks() {
		final MeanDistanceObjective none = settingOne("none");
		final MeanDistanceMinimizer.Result free = MeanDistanceMinimizer.minimise(none, MeanDistanceMinimizer.defaultStarts());
		final MeanDistanceMinimizer.Result r2 = MeanDistanceMinimizer.minimise(settingOne("r2"), MeanDistanceMinimizer.defaultStarts());
		final RadialDivisionModel truth = RadialDivisionModel.division(W, W, 3e-9, 1060, 990);
		final double[] t = truth.parameters();
		// the collapse: centre many tile widths away, K far below the truth, and D below that of the truth
		final double distance = Math.hypot(free.cx, free.cy) * W / 2;
		assertTrue(distance > 5 * W, "unregularised centre only " + distance + " px from the middle");
		assertTrue(free.k / (0.25 * W * W) < 0.01 * 3e-9, "K " + free.k / (0.25 * W * W));
		assertTrue(free.meanD < none.meanD(t[0], t[1], t[2]), "D " + free.meanD);
		assertTrue(free.meanD < r2.meanD, free.meanD + " vs R2 " + r2.meanD);
		// R2 keeps the centre within 10% of the tile of the middle, with K of the right size
		assertTrue(Math.hypot(r2.cx, r2.cy) * W / 2 < 0.1 * W, "R2 centre " + r2.cx + ", " + r2.cy);
		assertEquals(3e-9, r2.k / (0.25 * W * W), 0.8 * 3e-9);
		assertTrue(free.converged && r2.converged);
	}

	@Test
	void withTheRightOffsetsTheMeanDistanceObjectiveFindsTheTruth() {
		final SyntheticMatches s = SyntheticMatches.report(W);
		final RadialDivisionModel truth = RadialDivisionModel.division(W, W, 3e-9, 1060, 990);
		final List<PointMatch> m = s.matches(truth, 1000, 0.3, 0, 2);
		final MeanDistanceObjective f = SweepObjective.of(m, s.sizes, s.offsets, "T0", FitOptions.reportMethod());
		final MeanDistanceMinimizer.Result r = MeanDistanceMinimizer.minimise(f, MeanDistanceMinimizer.defaultStarts());
		assertEquals(3e-9, r.k / (0.25 * W * W), 0.03 * 3e-9);
		assertEquals(1060, W / 2 * (1 + r.cx), 0.01 * W);
	}
}
