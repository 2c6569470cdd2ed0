package org.overlaplens.fit;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.apache.commons.math3.fitting.leastsquares.LeastSquaresBuilder;
import org.apache.commons.math3.fitting.leastsquares.LevenbergMarquardtOptimizer;
import org.junit.jupiter.api.Test;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.LensModel;
import org.overlaplens.model.PolynomialModel;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.model.TilePlacement;

class LevenbergMarquardtTest {

	/** commons-math's Levenberg-Marquardt on the stored Jacobian: the reference minimiser. */
	private static double[] reference(final ReprojectionProblem pr, final double[] weight, final double[] theta0) {
		final int rows = 4 * pr.n, p = theta0.length;
		return new LevenbergMarquardtOptimizer().optimize(new LeastSquaresBuilder().start(theta0).model(point -> {
			final double[] r = new double[rows];
			pr.evaluate(point, weight, r, null, null);
			return r;
		}, point -> {
			final double[][] j = new double[rows][p];
			pr.evaluate(point, weight, new double[rows], j, null);
			return j;
		}).target(new double[rows]).maxEvaluations(2000).maxIterations(500).build()).getPoint().toArray();
	}

	@Test
	void reachesTheMinimumOfTheReferenceOptimiser() {
		final SyntheticMatches s = SyntheticMatches.report(1024);
		final RadialDivisionModel truth = RadialDivisionModel.division(1024, 1024, 2e-8, 530, 500);
		final List<PointMatch> m = s.matches(truth, 400, 0.3, 0, 3);
		final LensModel[] templates = { truth.identity(), PolynomialModel.identity(1024, 1024, 3) };
		for (final LensModel t : templates) for (final TilePlacement kind : new TilePlacement[] {
			TilePlacement.TRANSLATION, TilePlacement.AFFINE })
		{
			final IndexedMatches d = IndexedMatches.of(m, s.sizes, s.perturbedOffsets(3, 2), "T0");
			final ReprojectionProblem pr = new ReprojectionProblem(d, t, kind);
			final double[] weight = new double[pr.n];
			for (int i = 0; i < pr.n; i++) weight[i] = i % 5 == 0 ? 0.3 : 1;
			final NormalEquations eq = new NormalEquations(pr, weight, null);
			final double[] theta0 = pr.pack(t, d.initialPlacements(kind));
			final double[] ours = LevenbergMarquardt.minimize(eq, theta0), ref = reference(pr, weight, theta0);
			final double costOurs = eq.at(ours, (double[][]) null, null), costRef = eq.at(ref, (double[][]) null, null);
			assertEquals(costRef, costOurs, 1e-8 * costRef, t.type() + " " + kind + " cost at the minimum");
			// the parameters agree to a small fraction of their standard errors (both stop within the tolerance)
			final double[][] jtj = new double[ours.length][ours.length];
			eq.at(ours, jtj, new double[ours.length]);
			final double[][] cov = new Covariance(jtj).inverse;
			final double s2 = costOurs / (2 * pr.n - ours.length);
			for (int j = 0; j < ours.length; j++)
				assertEquals(ref[j], ours[j], 0.01 * Math.sqrt(cov[j][j] * s2), t.type() + " " + kind + " parameter " + j);
			// a distorted start is fitted: the identity is not the answer
			assertTrue(eq.at(theta0, (double[][]) null, null) > 2 * costOurs, "the start was already optimal");
		}
	}

	@Test
	void startsAtTheMinimumStayThere() {
		final SyntheticMatches s = SyntheticMatches.report(1024);
		final RadialDivisionModel truth = RadialDivisionModel.division(1024, 1024, 6e-9, 530, 500);
		final List<PointMatch> m = s.matches(truth, 300, 0, 0, 5);
		final IndexedMatches d = IndexedMatches.of(m, s.sizes, s.offsets, "T0");
		final ReprojectionProblem pr = new ReprojectionProblem(d, truth.identity(), TilePlacement.TRANSLATION);
		final double[] theta = pr.pack(truth, d.initialPlacements(TilePlacement.TRANSLATION));
		assertArrayEquals(theta, LevenbergMarquardt.minimize(new NormalEquations(pr, pr.unitWeights(), null), theta),
			1e-9);
	}

	@Test
	void choleskySolvesAndRefusesIndefiniteMatrices() {
		final double[][] m = { { 4, 2, 0.4 }, { 0, 3, 0.5 }, { 0, 0, 2 } };
		final double[] g = { 1, -2, 0.5 }, x = new double[3];
		final double[][] full = { { 4, 2, 0.4 }, { 2, 3, 0.5 }, { 0.4, 0.5, 2 } };
		assertTrue(LevenbergMarquardt.solveCholesky(m, g, x));
		for (int i = 0; i < 3; i++) {
			double v = 0;
			for (int j = 0; j < 3; j++) v += full[i][j] * x[j];
			assertEquals(-g[i], v, 1e-12);
		}
		assertFalse(LevenbergMarquardt.solveCholesky(new double[][] { { 1, 2 }, { 0, 1 } }, new double[2],
			new double[2]));
	}

	/** A user's stop (Fiji's cancel) ends the minimisation between iterations, as a CANCELLED error. */
	@Test
	void stopsBetweenIterationsWhenCancelled() {
		final SyntheticMatches s = SyntheticMatches.report(1024);
		final RadialDivisionModel truth = RadialDivisionModel.division(1024, 1024, 2e-8, 530, 500);
		final IndexedMatches d = IndexedMatches.of(s.matches(truth, 400, 0.3, 0, 3), s.sizes, s.perturbedOffsets(3, 2),
			"T0");
		final ReprojectionProblem pr = new ReprojectionProblem(d, truth.identity(), TilePlacement.TRANSLATION);
		final double[] weight = new double[pr.n];
		java.util.Arrays.fill(weight, 1);
		final NormalEquations eq = new NormalEquations(pr, weight, null);
		final double[] theta0 = pr.pack(truth.identity(), d.initialPlacements(TilePlacement.TRANSLATION));
		final int[] iterations = { 0 };
		final org.overlaplens.OverlapLensException e = org.junit.jupiter.api.Assertions.assertThrows(
			org.overlaplens.OverlapLensException.class, () -> org.overlaplens.util.Cancellation.during(
				() -> ++iterations[0] > 2, () -> LevenbergMarquardt.minimize(eq, theta0)));
		assertEquals(org.overlaplens.OverlapLensException.Kind.CANCELLED, e.kind());
		assertEquals(3, iterations[0], "stopped at the third iteration's check");
	}
}
