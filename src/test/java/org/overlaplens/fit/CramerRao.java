package org.overlaplens.fit;

import java.util.List;
import java.util.Map;

import org.overlaplens.match.PointMatch;
import org.overlaplens.model.LensModel;
import org.overlaplens.model.TilePlacement;

/**
 * Cramer-Rao bound of the default estimator's problem: with independent Gaussian localisation noise
 * sigma per coordinate in both points of a match, the pairwise raw-pixel residual has covariance
 * 2 sigma^2 per coordinate, so the Fisher information is J^T J / (2 sigma^2) with J the Jacobian of
 * {@link ReprojectionProblem} (each match counted once) at the truth, on noise-free matches (J^T J summed by
 * {@link NormalEquations}, J never stored). Placements
 * are unknowns (estimated jointly), as in docs/method.md's table. Only the tests and the benchmark use it, so it
 * lives beside them.
 */
public final class CramerRao {

	private CramerRao() {}

	/**
	 * Lower bounds on the standard deviations of the model parameters in report units
	 * ({@link LensModel#reportNames()}), for translation placements at the true offsets.
	 */
	public static double[] modelBound(final List<PointMatch> exactMatches, final Map<String, int[]> tileSizes,
		final Map<String, double[]> trueOffsets, final String fixedTile, final LensModel truth, final double sigma)
	{
		final IndexedMatches d = IndexedMatches.of(exactMatches, tileSizes, trueOffsets, fixedTile);
		final ReprojectionProblem pr = new ReprojectionProblem(d, truth.identity(), TilePlacement.TRANSLATION);
		final double[] theta = pr.pack(truth, d.initialPlacements(TilePlacement.TRANSLATION));
		final double[][] jtj = new double[theta.length][theta.length];
		new NormalEquations(pr, pr.unitWeights(), null).at(theta, jtj, new double[theta.length]);
		final Covariance c = new Covariance(jtj);
		final double[] scale = truth.reportScale();
		final double[] sd = new double[truth.parameterCount()];
		for (int j = 0; j < sd.length; j++)
			sd[j] = Math.sqrt(2 * sigma * sigma * c.inverse[j][j]) * Math.abs(scale[j]);
		return sd;
	}
}
