package org.overlaplens.fit;

import java.util.ArrayList;
import java.util.List;

/**
 * k-fold held-out residual: the inlier matches are dealt into k folds (seeded shuffle); each fold is
 * left out, the model refitted on the rest (from the full fit's solution: the minimiser does not
 * depend on the start, this only saves iterations), and the left-out matches' raw-pixel residuals
 * are collected. The outlier classification of the full fit is kept, so gross outliers do not swamp
 * the figure.
 */
final class KFold {

	private KFold() {}

	static ResidualStats heldout(final MatchData d, final ReprojectionProblem pr, final FitOptions o,
		final double[] theta, final boolean[] inlier, final String objective)
	{
		final List<Integer> in = new ArrayList<>();
		for (int i = 0; i < pr.n; i++) if (inlier[i]) in.add(i);
		final int[] perm = LensEstimator.shuffled(in.size(), o.seed);
		final int[] fold = new int[pr.n];
		java.util.Arrays.fill(fold, -1);
		for (int k = 0; k < perm.length; k++) fold[in.get(perm[k])] = k % o.folds;
		final double[] held = new double[in.size()];
		int h = 0;
		final double[] rho = new double[pr.n];
		final double[] r = new double[4 * pr.n];
		final double[] saved = pr.weight.clone();
		for (int f = 0; f < o.folds; f++) {
			final boolean[] train = new boolean[pr.n];
			for (int i = 0; i < pr.n; i++) {
				train[i] = fold[i] >= 0 && fold[i] != f;
				pr.weight[i] = train[i] ? 1 : 0;
			}
			final double[] t = Objective.PAPER.toString().equals(objective) ? PaperEstimate.refit(d, pr, o, train) :
				LensEstimator.solve(pr, theta);
			pr.evaluate(t, r, null, rho);
			for (int i = 0; i < pr.n; i++) if (fold[i] == f) held[h++] = rho[i];
		}
		System.arraycopy(saved, 0, pr.weight, 0, saved.length);
		return new ResidualStats(java.util.Arrays.copyOf(held, h));
	}
}
