package org.overlaplens.fit;

import org.overlaplens.OverlapLensException;
import org.overlaplens.model.LensFamily;

/**
 * The report's estimator as a whole: tracks from all matches (no outlier rejection, as in the report),
 * offsets fixed at the given ones, {@link PaperFit} on the division model. Residuals, standard errors
 * (model columns of the raw-pixel Jacobian, offsets known) and the held-out figure are then computed
 * exactly as for the default objective, so the two can be compared.
 */
final class PaperEstimate {

	private PaperEstimate() {}

	static PaperObjective objective(final MatchData d, final FitOptions o, final boolean[] use) {
		final int sigma = o.regularizer.sigma;
		final double[] ox = new double[d.ids.size()], oy = new double[d.ids.size()];
		for (int t = 0; t < ox.length; t++) {
			ox[t] = d.offsets[t][0];
			oy[t] = d.offsets[t][1];
		}
		return new PaperObjective(d.tracks(use), ox, oy, d.width, d.height, sigma, o.lambda);
	}

	static LensFit fit(final MatchData d, final ReprojectionProblem pr, final FitOptions o) {
		if (pr.template.parameterCount() != 3 || LensFamily.of(pr.template) != LensFamily.DIVISION)
			throw new OverlapLensException("the paper objective fits the division model only (eq. 1-2)");
		final boolean[] all = new boolean[pr.n];
		java.util.Arrays.fill(all, true);
		final PaperFit.Result r = PaperFit.minimise(objective(d, o, null), PaperFit.defaultStarts());
		final double[] theta0 = pr.pack(pr.template, d.initialPlacements(pr.placement));
		final double[] rhoBefore = new double[pr.n];
		pr.evaluate(theta0, new double[4 * pr.n], null, rhoBefore);
		final double[] theta = theta0.clone();
		theta[0] = r.k;
		theta[1] = r.cx;
		theta[2] = r.cy;
		final LensFit f = LensEstimator.finish(d, pr, o, theta, all, rhoBefore, Objective.PAPER.toString(), r.meanD, true, false);
		final double dist = Math.hypot(r.cx * 0.5 * d.width, r.cy * 0.5 * d.height);
		if (dist > Math.max(d.width, d.height)) f.warnings.add(String.format(java.util.Locale.ROOT, "the centre ended " +
			"%.0f px from the tile middle: the collapse of the report's objective (D shrinks in undistorted space); " +
			"use --regularizer r2 or the reprojection objective", dist));
		if (!r.converged) f.warnings.add("Nelder-Mead stopped at its evaluation limit before converging");
		return f;
	}

	/** Refit on a subset (k-fold): the model part changes, the offsets stay. */
	static double[] refit(final MatchData d, final ReprojectionProblem pr, final FitOptions o, final boolean[] use) {
		final PaperFit.Result r = PaperFit.minimise(objective(d, o, use), PaperFit.defaultStarts());
		final double[] theta = pr.pack(pr.template, d.initialPlacements(pr.placement));
		theta[0] = r.k;
		theta[1] = r.cx;
		theta[2] = r.cy;
		return theta;
	}
}
