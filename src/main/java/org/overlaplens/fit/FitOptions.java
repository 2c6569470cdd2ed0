package org.overlaplens.fit;

import org.overlaplens.model.TilePlacement;

/** Options of {@link LensEstimator}; public fields with the command line's defaults. */
public final class FitOptions {

	/** division, division2, brown, polynomial or auto. */
	public String model = "division";
	/** reprojection (default) or paper (the report's D, eq. 3-6, Nelder-Mead, offsets fixed). */
	public String objective = "reprojection";
	/** none, r1, r2 or r4 (eq. 4-6); the paper objective only. */
	public String regularizer = "none";
	public double lambda = 1;
	public TilePlacement tileModel = TilePlacement.TRANSLATION;
	/** Polynomial degree. */
	public int degree = 5;
	/** k of the k-fold held-out residual; 0 or 1 skips it. */
	public int folds = 5;
	public long seed = 1;
	/** Outlier rejection threshold in robust sigmas (MAD-based). */
	public double rejectSigma = 4;
	/** Huber threshold in robust sigmas. */
	public double huberSigma = 2;
	public int maxRobustRounds = 8;
	/** Near-tie margin of --model auto: a simpler family wins when within this fraction of the best. */
	public double autoTie = 0.02;
	/** Threads for the estimator's passes over the matches; the result does not depend on it. */
	public int threads = 1;

	public static final String[] FAMILIES = { "division", "division2", "brown", "polynomial" };
}
