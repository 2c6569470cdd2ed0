package org.overlaplens.fit;

/**
 * One way of fitting a lens model (and the tile placements) to {@link IndexedMatches}: an objective and its
 * minimiser. Two implementations: {@link ReprojectionEstimator}, the default (raw-pixel reprojection residuals,
 * robust Levenberg-Marquardt, placements estimated jointly with the model), and {@link MeanDistanceEstimator},
 * the method report's estimator (mean distance of eq. 3 plus a regulariser of eq. 4-6, Nelder-Mead, offsets
 * held fixed). Both express their result in the parameter vector of one {@link ReprojectionProblem}, so that
 * {@link FitSummary} computes residuals, standard errors and the k-fold held-out figure ({@link KFold}) the
 * same way for either.
 */
interface Estimator {

	/** The objective's name as result.json writes it ("reprojection", "paper"). */
	String objective();

	/** The fit on all matches. */
	Solution fit();

	/**
	 * The parameter vector refitted on the matches where train[i] only (one fold of {@link KFold}); the start
	 * is the full fit's solution. The estimator keeps its own weights: nothing of the full fit changes.
	 */
	double[] refit(boolean[] train, Solution full);

	/**
	 * The same estimator running its passes over the matches on the caller's thread: for the choice's folds and
	 * candidates, which run side by side instead (the same bits: the passes' chunks do not depend on the threads).
	 */
	default Estimator serial() {
		return this;
	}
}
