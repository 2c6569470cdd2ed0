package org.overlaplens.fit;

import java.util.List;

/** What an {@link Estimator} found, before {@link FitSummary} adds residuals and uncertainty. */
final class Solution {

	/** The {@link ReprojectionProblem}'s parameter vector: the model's parameters, then the free placements. */
	final double[] theta;
	/** The matches the fit kept (outlier rejection; all of them for the mean-distance objective). */
	final boolean[] inlier;
	/** Per match, the residual magnitude of the identity model at the initial placements (the "before" state). */
	final double[] rhoBefore;
	/** Whether the placements were estimated (their standard errors then come with the model's). */
	final boolean placementsEstimated;
	/** The mean-distance objective's final mean D (eq. 3) in px; NaN for the reprojection objective. */
	final double meanDistance;
	/** The estimator's own warnings, listed after the summary's. */
	final List<String> warnings;

	Solution(final double[] theta, final boolean[] inlier, final double[] rhoBefore,
		final boolean placementsEstimated, final double meanDistance, final List<String> warnings)
	{
		this.theta = theta;
		this.inlier = inlier;
		this.rhoBefore = rhoBefore;
		this.placementsEstimated = placementsEstimated;
		this.meanDistance = meanDistance;
		this.warnings = warnings;
	}
}
