package org.overlaplens.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.List;

import org.junit.jupiter.api.Test;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.BrownConradyModel;
import org.overlaplens.model.LensModel;
import org.overlaplens.model.PolynomialModel;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.model.TilePlacement;

class ReprojectionProblemTest {

	/** The analytic Jacobian (implicit differentiation through the inverse) against central differences. */
	@Test
	void analyticJacobianMatchesFiniteDifferences() {
		final SyntheticMatches s = SyntheticMatches.report(1024);
		final RadialDivisionModel truth = RadialDivisionModel.division(1024, 1024, 6e-9, 530, 500);
		final List<PointMatch> m = s.matches(truth, 300, 0.3, 0.1, 5);
		final double[] poly = new double[2 * PolynomialModel.termCount(3)];
		for (int i = 0; i < poly.length; i++) poly[i] = 0.002 * Math.sin(i + 1);
		final LensModel[] models = { truth, new PolynomialModel(1024, 1024, 3, poly),
			new BrownConradyModel(1024, 1024, new double[] { 0.01, 0.001, 0.002, -0.001 }),
			RadialDivisionModel.division2(1024, 1024, 6e-9, 2e-15, 520, 510) };
		for (final LensModel model : models) for (final TilePlacement kind : TilePlacement.values()) {
			final IndexedMatches d = IndexedMatches.of(m, s.sizes, s.perturbedOffsets(2, 1), "T0");
			final ReprojectionProblem pr = new ReprojectionProblem(d, model.identity(), kind);
			final double[][] q = d.initialPlacements(kind);
			for (int t = 1; t < q.length; t++) for (int k = 2; k < kind.count; k++) q[t][k] = 0.3 * (k - 1) * t;
			final double[] theta = pr.pack(model, q);
			final int rows = 4 * pr.n, p = theta.length;
			final double[] r = new double[rows], rp = new double[rows], rm = new double[rows];
			final double[][] jac = new double[rows][p];
			pr.evaluate(theta, pr.unitWeights(), r, jac, null);
			for (int j = 0; j < p; j++) {
				final double h = j < model.parameterCount() ? 1e-7 : 1e-4;
				final double[] tp = theta.clone(), tm = theta.clone();
				tp[j] += h;
				tm[j] -= h;
				pr.evaluate(tp, pr.unitWeights(), rp, null, null);
				pr.evaluate(tm, pr.unitWeights(), rm, null, null);
				double maxErr = 0, maxVal = 0;
				for (int i = 0; i < rows; i++) {
					final double fd = (rp[i] - rm[i]) / (2 * h);
					maxErr = Math.max(maxErr, Math.abs(fd - jac[i][j]));
					maxVal = Math.max(maxVal, Math.abs(fd));
				}
				assertEquals(0, maxErr, 1e-5 * (1 + maxVal), model.type() + " " + kind + " column " + j);
			}
		}
	}

	@Test
	void residualsVanishAtTheTruth() {
		final SyntheticMatches s = SyntheticMatches.report(1024);
		final RadialDivisionModel truth = RadialDivisionModel.division(1024, 1024, 6e-9, 530, 500);
		final List<PointMatch> m = s.matches(truth, 300, 0, 0, 5);
		final IndexedMatches d = IndexedMatches.of(m, s.sizes, s.offsets, "T0");
		final ReprojectionProblem pr = new ReprojectionProblem(d, truth.identity(), TilePlacement.TRANSLATION);
		final double[] rho = new double[pr.n];
		pr.evaluate(pr.pack(truth, d.initialPlacements(TilePlacement.TRANSLATION)), pr.unitWeights(),
			new double[4 * pr.n], null, rho);
		for (final double v : rho) assertEquals(0, v, 1e-7);
	}
}
