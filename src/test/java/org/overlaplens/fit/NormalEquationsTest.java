package org.overlaplens.fit;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.Test;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.model.TilePlacement;
import org.overlaplens.util.Parallel;

class NormalEquationsTest {

	/** The streamed normal equations equal J^T J and J^T r of the stored Jacobian, weights included. */
	@Test
	void normalEquationsEqualThoseOfTheFullJacobian() {
		final SyntheticMatches s = SyntheticMatches.report(1024);
		final RadialDivisionModel truth = RadialDivisionModel.division(1024, 1024, 6e-9, 530, 500);
		final List<PointMatch> m = s.matches(truth, 300, 0.3, 0.1, 5);
		for (final TilePlacement kind : TilePlacement.values()) {
			final IndexedMatches d = IndexedMatches.of(m, s.sizes, s.perturbedOffsets(2, 1), "T1");
			final ReprojectionProblem pr = new ReprojectionProblem(d, truth.identity(), kind);
			final double[] weight = new double[pr.n];
			for (int i = 0; i < pr.n; i++) weight[i] = i % 7 == 0 ? 0 : 0.5 + (i % 3);
			final NormalEquations eq = new NormalEquations(pr, weight, null);
			final double[] theta = pr.pack(truth, d.initialPlacements(kind));
			final int rows = 4 * pr.n, p = theta.length;
			final double[] r = new double[rows];
			final double[][] jac = new double[rows][p];
			pr.evaluate(theta, weight, r, jac, null);
			final double[][] jtj = new double[p][p];
			final double[] jtr = new double[p];
			final double cost = eq.at(theta, jtj, jtr);
			double ss = 0;
			for (final double v : r) ss += v * v;
			assertEquals(ss, cost, 1e-9 * ss, kind + " cost");
			assertEquals(cost, eq.at(theta, (double[][]) null, null), 0, kind + " cost without the Jacobian");
			for (int a = 0; a < p; a++) {
				double g = 0;
				for (int i = 0; i < rows; i++) g += jac[i][a] * r[i];
				assertEquals(g, jtr[a], 1e-9 * (1 + Math.abs(g)), kind + " J'r " + a);
				for (int b = a; b < p; b++) {
					double v = 0;
					for (int i = 0; i < rows; i++) v += jac[i][a] * jac[i][b];
					assertEquals(v, jtj[a][b], 1e-9 * (1 + Math.abs(v)), kind + " J'J " + a + "," + b);
				}
			}
		}
	}

	/** A penalised problem adds exactly theta_m^T P theta_m, P and P theta_m on the model block, nothing else. */
	@Test
	void aPenaltyAddsItsQuadraticFormToTheModelBlockOnly() {
		final SyntheticMatches s = SyntheticMatches.grid(512, 2, 2, 0.2);
		final org.overlaplens.model.PolynomialModel truth = LensEstimatorTest.nonRadialTruth(512);
		final List<PointMatch> m = s.matches(truth, 400, 0.3, 0, 7);
		final IndexedMatches d = IndexedMatches.of(m, s.sizes, s.perturbedOffsets(2, 1), s.ids.get(0));
		final ReprojectionProblem pr = new ReprojectionProblem(d, truth.identity(), TilePlacement.TRANSLATION);
		final int nm = pr.modelCount(), p = pr.parameterCount();
		final double[][] pen = org.overlaplens.model.BendingEnergy.matrix(truth, 3);
		for (final double[] row : pen) for (int j = 0; j < nm; j++) row[j] *= 1e3;
		final double[] theta = pr.pack(truth, d.initialPlacements(TilePlacement.TRANSLATION));
		final double[][] a = new double[p][p], b = new double[p][p];
		final double[] ga = new double[p], gb = new double[p];
		final double ca = new NormalEquations(pr, pr.unitWeights(), null).at(theta, a, ga);
		final double cb = new NormalEquations(pr.penalised(pen, null), pr.unitWeights(), null).at(theta, b, gb);
		double e = 0;
		for (int i = 0; i < nm; i++) for (int j = 0; j < nm; j++) e += theta[i] * pen[i][j] * theta[j];
		assertTrue(e > 0);
		assertEquals(ca + e, cb, 1e-12 * cb, "cost");
		for (int i = 0; i < p; i++) {
			double g = 0;
			for (int j = 0; j < nm && i < nm; j++) g += pen[i][j] * theta[j];
			assertEquals(ga[i] + g, gb[i], 1e-12 * (1 + Math.abs(gb[i])), "J'r " + i);
			for (int j = i; j < p; j++)
				assertEquals(a[i][j] + (i < nm && j < nm ? pen[i][j] : 0), b[i][j], 1e-12 * (1 + Math.abs(b[i][j])));
		}
	}

	/** Chunked, threaded passes give the same bits for any thread count (the pipeline promises that). */
	@Test
	void normalEquationsDoNotDependOnTheThreadCount() {
		final SyntheticMatches s = SyntheticMatches.report(1024);
		final RadialDivisionModel truth = RadialDivisionModel.division(1024, 1024, 6e-9, 530, 500);
		final List<PointMatch> m = s.matches(truth, 60000, 0.3, 0.02, 9);
		final IndexedMatches d = IndexedMatches.of(m, s.sizes, s.perturbedOffsets(2, 1), "T0");
		final ReprojectionProblem pr = new ReprojectionProblem(d, truth.identity(), TilePlacement.AFFINE);
		assertTrue(pr.n >= 3 * NormalEquations.CHUNK, pr.n + " matches: too few for several chunks");
		final double[] theta = pr.pack(truth, d.initialPlacements(TilePlacement.AFFINE));
		final int p = theta.length;
		double[][] first = null;
		double[] firstG = null;
		double firstCost = 0;
		for (final int threads : new int[] { 1, 2, 5 }) {
			final double[][] jtj = new double[p][p];
			final double[] jtr = new double[p];
			final double cost;
			try (Parallel parallel = new Parallel(threads)) {
				final NormalEquations eq = new NormalEquations(pr, pr.unitWeights(), parallel);
				cost = eq.at(theta, jtj, jtr);
				assertEquals(cost, eq.at(theta, (double[][]) null, null), 0, "cost without the Jacobian");
			}
			if (first == null) {
				first = jtj;
				firstG = jtr;
				firstCost = cost;
				continue;
			}
			assertEquals(firstCost, cost, 0, threads + " threads: cost");
			assertArrayEquals(firstG, jtr, 0, threads + " threads: J'r");
			for (int a = 0; a < p; a++) assertArrayEquals(first[a], jtj[a], 0, threads + " threads: J'J row " + a);
		}
	}

	/** The weights are the object's own: changing the caller's array afterwards changes nothing. */
	@Test
	void weightsAreCopied() {
		final SyntheticMatches s = SyntheticMatches.report(1024);
		final RadialDivisionModel truth = RadialDivisionModel.division(1024, 1024, 6e-9, 530, 500);
		final List<PointMatch> m = s.matches(truth, 200, 0.3, 0.1, 5);
		final IndexedMatches d = IndexedMatches.of(m, s.sizes, s.perturbedOffsets(2, 1), "T0");
		final ReprojectionProblem pr = new ReprojectionProblem(d, truth.identity(), TilePlacement.TRANSLATION);
		final double[] theta = pr.pack(truth, d.initialPlacements(TilePlacement.TRANSLATION));
		final double[] weight = pr.unitWeights();
		final NormalEquations eq = new NormalEquations(pr, weight, null);
		final double cost = eq.at(theta, (double[][]) null, null);
		java.util.Arrays.fill(weight, 0);
		assertEquals(cost, eq.at(theta, (double[][]) null, null), 0);
		assertTrue(cost > 0);
		assertEquals(0, new NormalEquations(pr, weight, null).at(theta, (double[][]) null, null), 0);
	}

	/**
	 * The dense J^T J and J^T r are, bit for bit, the row-by-row sums in match order (one chunk): the fused update
	 * of a match's 4 rows must not change the order of the additions (the golden outputs depend on it).
	 */
	@Test
	void theDenseNormalEquationsAreTheRowOrderSumsBitForBit() {
		final SyntheticMatches s = SyntheticMatches.report(1024);
		final RadialDivisionModel truth = RadialDivisionModel.division(1024, 1024, 6e-9, 530, 500);
		final List<PointMatch> m = s.matches(truth, 200, 0.3, 0.1, 9);
		for (final TilePlacement kind : TilePlacement.values()) {
			final IndexedMatches d = IndexedMatches.of(m, s.sizes, s.perturbedOffsets(2, 1), "T1");
			final org.overlaplens.model.LensModel t = org.overlaplens.model.PolynomialModel.identity(1024, 1024, 3);
			final ReprojectionProblem pr = new ReprojectionProblem(d, t, kind);
			final double[] weight = new double[pr.n];
			for (int i = 0; i < pr.n; i++) weight[i] = i % 7 == 0 ? 0 : 0.5 + (i % 3);
			final NormalEquations eq = new NormalEquations(pr, weight, null);
			final double[] theta = pr.pack(t, d.initialPlacements(kind));
			for (int j = 0; j < t.parameterCount(); j++) theta[j] = 1e-3 * Math.sin(j + 1);
			final int rows = 4 * pr.n, p = theta.length;
			final double[] r = new double[rows];
			final double[][] jac = new double[rows][p];
			pr.evaluate(theta, weight, r, jac, null);
			final double[][] jtj = new double[p][p];
			final double[] jtr = new double[p];
			eq.at(theta, jtj, jtr);
			for (int a = 0; a < p; a++) {
				double g = 0;
				for (int i = 0; i < rows; i++) if (weight[i / 4] != 0) g += jac[i][a] * r[i];
				assertEquals(g, jtr[a], 0, kind + " J'r " + a);
				for (int b = a; b < p; b++) {
					double v = 0;
					for (int i = 0; i < rows; i++) if (weight[i / 4] != 0) v += jac[i][a] * jac[i][b];
					assertEquals(v, jtj[a][b], 0, kind + " J'J " + a + "," + b);
				}
			}
		}
	}

	/** The same for the tile graph's sparse layout (forced on a small montage): the row-order sums, bit for bit. */
	@Test
	void theSparseNormalEquationsAreTheRowOrderSumsBitForBit() {
		final SyntheticMatches s = SyntheticMatches.grid(512, 3, 3, 0.2);
		final RadialDivisionModel truth = RadialDivisionModel.division(512, 512, 2e-8, 260, 250);
		final List<PointMatch> m = s.matches(truth, 300, 0.3, 0.05, 4);
		final IndexedMatches d = IndexedMatches.of(m, s.sizes, s.perturbedOffsets(2, 1), s.ids.get(0));
		final org.overlaplens.model.LensModel t = org.overlaplens.model.PolynomialModel.identity(512, 512, 3);
		final ReprojectionProblem pr = new ReprojectionProblem(d, t, TilePlacement.AFFINE).withDenseLimit(0);
		final double[] weight = new double[pr.n];
		for (int i = 0; i < pr.n; i++) weight[i] = i % 7 == 0 ? 0 : 0.5 + (i % 3);
		final NormalEquations eq = new NormalEquations(pr, weight, null);
		final double[] theta = pr.pack(t, d.initialPlacements(TilePlacement.AFFINE));
		for (int j = 0; j < t.parameterCount(); j++) theta[j] = 1e-3 * Math.cos(j + 1);
		final int rows = 4 * pr.n, p = theta.length;
		final double[] r = new double[rows];
		final double[][] jac = new double[rows][p];
		pr.evaluate(theta, weight, r, jac, null);
		final TileGraphNormal n = (TileGraphNormal) eq.matrix();
		final double[] jtr = new double[p];
		eq.at(theta, n, jtr);
		final int[] pos = n.layout.pos;
		for (int a = 0; a < p; a++) {
			double g = 0;
			for (int i = 0; i < rows; i++) if (weight[i / 4] != 0) g += jac[i][a] * r[i];
			assertEquals(g, jtr[a], 0, "J'r " + a);
			for (int b = a; b < p; b++) {
				double v = 0;
				for (int i = 0; i < rows; i++) if (weight[i / 4] != 0) v += jac[i][a] * jac[i][b];
				assertEquals(v, n.a.get(pos[a], pos[b]), 0, "J'J " + a + "," + b);
			}
		}
	}
}
