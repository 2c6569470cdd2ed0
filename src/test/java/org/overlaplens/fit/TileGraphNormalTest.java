package org.overlaplens.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.apache.commons.math3.linear.Array2DRowRealMatrix;
import org.apache.commons.math3.linear.LUDecomposition;
import org.apache.commons.math3.linear.RealMatrix;
import org.junit.jupiter.api.Test;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.model.TilePlacement;

class TileGraphNormalTest {

	private static final int W = 512;
	/**
	 * Ways to the same inverse agree to about machine precision times the normal matrix's condition, cond(J)^2 =
	 * 2.8e9 here: measured, Cholesky-Takahashi (sparse) and LU of the whole matrix within 3e-7 relative, the dense
	 * layout's eigendecomposition pseudo-inverse 5e-6 from both.
	 */
	private static final double TOLERANCE = 2e-5;

	private static double relative(final double a, final double b) {
		return Math.abs(a - b) / Math.max(1e-300, Math.max(Math.abs(a), Math.abs(b)));
	}

	/**
	 * On a 5 x 5 montage with affine tiles the sparse layout (forced) and the dense one (forced) give the same fit:
	 * the same model and placements, the same lens covariance (the sparse model block is the inverse of the Schur
	 * complement), the same offset standard errors, and a condition number within the estimate's few per cent.
	 */
	@Test
	void theSparseLayoutGivesTheDenseFitAndLensCovariance() {
		final SyntheticMatches s = SyntheticMatches.grid(W, 5, 5, 0.15);
		final RadialDivisionModel truth = RadialDivisionModel.division(W, W, 3e-7, 0.52 * W, 0.47 * W);
		final List<PointMatch> m = s.matches(truth, 4000, 0.2, 0.02, 11);
		final IndexedMatches d = IndexedMatches.of(m, s.sizes, s.perturbedOffsets(2, 3), s.ids.get(0));
		final FitOptions o = new FitOptions();
		final ReprojectionProblem base = new ReprojectionProblem(d, truth.identity(), TilePlacement.AFFINE);
		final ReprojectionProblem dense = base.withDenseLimit(Integer.MAX_VALUE), sparse = base.withDenseLimit(0);
		assertFalse(dense.sparse());
		assertTrue(sparse.sparse());
		final Estimator ed = new ReprojectionEstimator(d, dense, o, null, "division", null);
		final Estimator es = new ReprojectionEstimator(d, sparse, o, null, "division", null);
		final Solution sd = ed.fit(), ss = es.fit();
		for (int j = 0; j < sd.theta.length; j++)
			assertEquals(sd.theta[j], ss.theta[j], 1e-7 * (1 + Math.abs(sd.theta[j])), "parameter " + j);
		// the covariance at one and the same point: to rounding
		final double[] weight = new double[base.n];
		for (int i = 0; i < base.n; i++) weight[i] = sd.inlier[i] ? 1 : 0;
		final Covariance cd = FitSummary.covariance(dense, weight, sd.theta, true);
		final Covariance cs = FitSummary.covariance(sparse, weight, sd.theta, true);
		final int nm = base.modelCount();
		// a third way, LU of the whole matrix, as the yardstick
		final int p = sd.theta.length;
		final double[][] jtj = new double[p][p];
		new NormalEquations(dense, weight, null).at(sd.theta, jtj, new double[p]);
		for (int i = 0; i < p; i++) for (int j = 0; j < i; j++) jtj[i][j] = jtj[j][i];
		final RealMatrix lu = new LUDecomposition(new Array2DRowRealMatrix(jtj)).getSolver().getInverse();
		assertEquals(nm, cs.inverse.length, "the sparse layout forms the model block only");
		for (int a = 0; a < nm; a++) for (int b = 0; b < nm; b++) {
			final double scale = Math.sqrt(cd.inverse[a][a] * cd.inverse[b][b]);
			assertEquals(lu.getEntry(a, b), cs.inverse[a][b], 1e-6 * scale, "lens covariance against LU " + a + "," + b);
			assertEquals(cd.inverse[a][b], cs.inverse[a][b], TOLERANCE * scale, "lens covariance " + a + "," + b);
		}
		for (int j = 0; j < sd.theta.length; j++)
			assertTrue(relative(cd.variance(j), cs.variance(j)) < TOLERANCE, "variance " + j + ": " + cd.variance(j) + " " + cs
				.variance(j));
		assertTrue(relative(cd.condition, cs.condition) < 0.05, cd.condition + " " + cs.condition);
		assertTrue(cs.condition <= cd.condition * (1 + 1e-6), "the estimate errs inwards");
		// and the summaries a user reads
		final LensFit fd = FitSummary.of(d, dense, ed, sd, 0, 1), fs = FitSummary.of(d, sparse, es, ss, 0, 1);
		for (int j = 0; j < nm; j++) {
			assertTrue(relative(fd.modelValues[j], fs.modelValues[j]) < 1e-6, "value " + j);
			assertTrue(relative(fd.modelStandardErrors[j], fs.modelStandardErrors[j]) < TOLERANCE, "se " + j);
		}
		assertEquals(fd.correctionUncertainty.rms, fs.correctionUncertainty.rms, TOLERANCE * fd.correctionUncertainty.rms);
		for (final String id : s.ids) for (int k = 0; k < 2; k++)
			assertEquals(fd.offsetStandardErrors.get(id)[k], fs.offsetStandardErrors.get(id)[k], TOLERANCE * (1e-9 + fd
				.offsetStandardErrors.get(id)[k]), id);
		assertEquals(fd.inliers, fs.inliers);
	}

	/**
	 * A 20 x 20 montage with affine tiles (2,394 placement parameters) takes the sparse layout by default; its
	 * envelope (the Cholesky factor's fill) is a small fraction of the dense p x p, and the fit recovers the lens.
	 */
	@Test
	void aLargeMontageIsSolvedInTheSparseLayout() {
		final int w = 256;
		final SyntheticMatches s = new SyntheticMatches(w, w);
		for (int r = 0; r < 20; r++) for (int c = 0; c < 20; c++)
			s.tile("r" + r + "c" + c, c * w * 0.85 + 0.3 * r, r * w * 0.85 - 0.2 * c);
		final RadialDivisionModel truth = RadialDivisionModel.division(w, w, 1.2e-6, 0.52 * w, 0.47 * w);
		final List<PointMatch> m = s.matches(truth, 3000, 0.2, 0, 13);
		final IndexedMatches d = IndexedMatches.of(m, s.sizes, s.perturbedOffsets(1, 3), s.ids.get(0));
		final ReprojectionProblem pr = new ReprojectionProblem(d, truth.identity(), TilePlacement.AFFINE);
		assertTrue(pr.sparse(), "sparse by default above " + NormalEquations.DENSE_LIMIT + " placement parameters");
		final NormalEquations eq = new NormalEquations(pr, pr.unitWeights(), null);
		final NormalMatrix a = eq.matrix();
		assertTrue(a instanceof TileGraphNormal, "not the dense layout");
		final long p = pr.parameterCount(), stored = ((TileGraphNormal) a).stored();
		// a band of at most two rows of 20 tiles (diagonal neighbours) of 6 parameters plus the model's rows, against p^2 / 2 for the dense triangle
		assertTrue(stored < p * (40 * 6 + pr.modelCount() + 1), stored + " entries for " + p + " parameters");
		assertTrue(stored < p * p / 10, stored + " of " + p * p);
		final FitOptions o = new FitOptions();
		o.tileModel = TilePlacement.AFFINE;
		final LensFit fit = LensEstimator.fitFamily(d, o, org.overlaplens.model.LensFamily.DIVISION, null, 0, null);
		final double k = fit.model.parameters()[0], kt = truth.parameters()[0];
		assertEquals(kt, k, 0.05 * Math.abs(kt), "K recovered");
	}
}
