package org.overlaplens.fit;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

/**
 * k-fold held-out residual of any {@link Estimator}: the inlier matches are dealt into k folds (seeded
 * shuffle); each fold is left out, the estimator refits on the rest (from the full fit's solution: the
 * minimiser does not depend on the start, this only saves iterations), and the left-out matches' raw-pixel
 * residuals are collected. The outlier classification of the full fit is kept, so gross outliers do not swamp
 * the figure. The estimator refits with weights of its own; the full fit is left as it was.
 */
final class KFold {

	private KFold() {}

	static ResidualStats heldout(final Estimator estimator, final ReprojectionProblem pr, final Solution full,
		final int folds, final long seed)
	{
		final List<Integer> in = new ArrayList<>();
		for (int i = 0; i < pr.n; i++) if (full.inlier[i]) in.add(i);
		final int[] perm = shuffled(in.size(), seed);
		final int[] fold = new int[pr.n];
		java.util.Arrays.fill(fold, -1);
		for (int k = 0; k < perm.length; k++) fold[in.get(perm[k])] = k % folds;
		final double[] held = new double[in.size()];
		int h = 0;
		final double[] rho = new double[pr.n];
		final double[] r = new double[4 * pr.n];
		final double[] ones = pr.unitWeights();
		for (int f = 0; f < folds; f++) {
			final boolean[] train = new boolean[pr.n];
			for (int i = 0; i < pr.n; i++) train[i] = fold[i] >= 0 && fold[i] != f;
			pr.evaluate(estimator.refit(train, full), ones, r, null, rho);
			for (int i = 0; i < pr.n; i++) if (fold[i] == f) held[h++] = rho[i];
		}
		return new ResidualStats(java.util.Arrays.copyOf(held, h));
	}

	/** A deterministic permutation for the folds. */
	static int[] shuffled(final int n, final long seed) {
		final int[] idx = new int[n];
		for (int i = 0; i < n; i++) idx[i] = i;
		final SplittableRandom rnd = new SplittableRandom(seed);
		for (int i = n - 1; i > 0; i--) {
			final int j = rnd.nextInt(i + 1);
			final int t = idx[i];
			idx[i] = idx[j];
			idx[j] = t;
		}
		return idx;
	}
}
