package org.overlaplens.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.apache.commons.math3.linear.Array2DRowRealMatrix;
import org.apache.commons.math3.linear.RealMatrix;
import org.apache.commons.math3.linear.SingularValueDecomposition;
import org.junit.jupiter.api.Test;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.model.TilePlacement;

class CovarianceTest {

	/**
	 * From the streamed normal equations, the covariance and condition number equal those of the stored
	 * Jacobian computed independently (commons-math's SVD of J: (J^T J)^-1 = V S^-2 V^T, condition of the
	 * column-normalised J = s_max / s_min).
	 */
	@Test
	void equalsTheSvdOfTheStoredJacobian() {
		final SyntheticMatches s = SyntheticMatches.report(1024);
		final RadialDivisionModel truth = RadialDivisionModel.division(1024, 1024, 6e-9, 530, 500);
		final List<PointMatch> m = s.matches(truth, 300, 0.3, 0, 5);
		for (final TilePlacement kind : new TilePlacement[] { TilePlacement.TRANSLATION, TilePlacement.AFFINE }) {
			final IndexedMatches d = IndexedMatches.of(m, s.sizes, s.perturbedOffsets(2, 1), "T0");
			final ReprojectionProblem pr = new ReprojectionProblem(d, truth.identity(), kind);
			final double[] theta = pr.pack(truth, d.initialPlacements(kind));
			final int rows = 4 * pr.n, p = theta.length;
			final double[][] jac = new double[rows][p];
			pr.evaluate(theta, pr.unitWeights(), new double[rows], jac, null);
			final double[][] jtj = new double[p][p];
			new NormalEquations(pr, pr.unitWeights(), null).at(theta, jtj, new double[p]);
			final Covariance c = new Covariance(jtj);
			final SingularValueDecomposition svd = new SingularValueDecomposition(new Array2DRowRealMatrix(jac, false));
			final double[] sv = svd.getSingularValues();
			final RealMatrix v = svd.getV();
			// forming J^T J squares the condition number: the relative error is about eps kappa^2
			final double tol = 1e-9 + 100 * Math.ulp(1.0) * c.condition * c.condition;
			for (int a = 0; a < p; a++) for (int b = 0; b < p; b++) {
				double ref = 0;
				for (int k = 0; k < p; k++) ref += v.getEntry(a, k) * v.getEntry(b, k) / (sv[k] * sv[k]);
				final double scale = Math.sqrt(Math.abs(c.inverse[a][a] * c.inverse[b][b]));
				assertEquals(ref, c.inverse[a][b], tol * scale, kind + " covariance " + a + "," + b);
			}
			final double[][] normalised = new double[rows][p];
			for (int b = 0; b < p; b++) {
				double n2 = 0;
				for (int i = 0; i < rows; i++) n2 += jac[i][b] * jac[i][b];
				for (int i = 0; i < rows; i++) normalised[i][b] = jac[i][b] / Math.sqrt(n2);
			}
			final double[] ns = new SingularValueDecomposition(new Array2DRowRealMatrix(normalised, false))
				.getSingularValues();
			assertEquals(ns[0] / ns[p - 1], c.condition, tol * c.condition, kind + " condition number");
			assertTrue(c.condition > 1 && c.condition < 1e8, kind + " a well-posed problem: " + c.condition);
		}
	}

	/** Only the upper triangle is read (NormalEquations leaves the lower one alone), and it is not changed. */
	@Test
	void readsTheUpperTriangleOnlyAndLeavesItsInputAlone() {
		final double[][] upper = { { 4, 1, 0.5 }, { -99, 3, 0.2 }, { 7, 1e9, 2 } };
		final double[][] copy = { upper[0].clone(), upper[1].clone(), upper[2].clone() };
		final Covariance c = new Covariance(upper);
		final double[][] full = { { 4, 1, 0.5 }, { 1, 3, 0.2 }, { 0.5, 0.2, 2 } };
		for (int a = 0; a < 3; a++) {
			for (int b = 0; b < 3; b++) {
				double id = 0;
				for (int k = 0; k < 3; k++) id += c.inverse[a][k] * full[k][b];
				assertEquals(a == b ? 1 : 0, id, 1e-12, "inverse times J'J at " + a + "," + b);
			}
			assertEquals(java.util.Arrays.toString(copy[a]), java.util.Arrays.toString(upper[a]), "input row " + a);
		}
	}

	/** A parameter the data do not touch: dropped from the pseudo-inverse, and the condition number says so. */
	@Test
	void anUnconstrainedDirectionIsDroppedAndMakesTheConditionInfinite() {
		final double[][] jtj = { { 2, 0.5, 0 }, { 0, 1, 0 }, { 0, 0, 0 } };
		final Covariance c = new Covariance(jtj);
		assertEquals(Double.POSITIVE_INFINITY, c.condition);
		for (int k = 0; k < 3; k++) {
			assertEquals(0, c.inverse[2][k], 0, "row of the unconstrained parameter");
			assertEquals(0, c.inverse[k][2], 0, "column of the unconstrained parameter");
		}
		// the constrained block is the inverse of [[2, 0.5], [0.5, 1]]
		final double det = 2 * 1 - 0.5 * 0.5;
		assertEquals(1 / det, c.inverse[0][0], 1e-12);
		assertEquals(2 / det, c.inverse[1][1], 1e-12);
		assertEquals(-0.5 / det, c.inverse[0][1], 1e-12);
	}
}
