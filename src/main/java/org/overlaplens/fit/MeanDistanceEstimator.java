package org.overlaplens.fit;

import java.util.ArrayList;
import java.util.List;

import org.overlaplens.model.LensFamily;
import org.overlaplens.OverlapLensException;

/**
 * The method report's estimator: tracks from all matches (no outlier rejection, as in the report), offsets
 * fixed at the given ones, the mean distance of eq. 3 (plus the regulariser of eq. 4-6,
 * {@link MeanDistanceObjective}) minimised by Nelder-Mead ({@link MeanDistanceMinimizer}) on the division
 * model. Its solution is written in the {@link ReprojectionProblem}'s parameter vector (the model part; the
 * placements stay at the initial offsets), so residuals, standard errors (model columns of the raw-pixel
 * Jacobian, offsets known) and the held-out figure are computed exactly as for the default objective and the
 * two can be compared.
 */
final class MeanDistanceEstimator implements Estimator {

	private final IndexedMatches data;
	private final ReprojectionProblem problem;
	private final FitOptions options;

	/** Refuses a template other than the one-term division model (eq. 1-2). */
	MeanDistanceEstimator(final IndexedMatches data, final ReprojectionProblem problem, final FitOptions options) {
		if (problem.template.parameterCount() != 3 || !LensFamily.DIVISION.toString().equals(problem.template.type()))
			throw new OverlapLensException("the paper objective fits the division model only (eq. 1-2)");
		this.data = data;
		this.problem = problem;
		this.options = options;
	}

	@Override
	public String objective() {
		return Objective.PAPER.toString();
	}

	/** The objective of eq. 3-6 on the matches where use[i] (null: all), offsets as given. */
	static MeanDistanceObjective objective(final IndexedMatches d, final FitOptions o, final boolean[] use) {
		final int sigma = o.regularizer.sigma;
		if (sigma < 0) throw new OverlapLensException("regularizer '" + o.regularizer + "' is not known (none, r1, " +
			"r2, r4)");
		final double[] ox = new double[d.ids.size()], oy = new double[d.ids.size()];
		for (int t = 0; t < ox.length; t++) {
			ox[t] = d.offsets[t][0];
			oy[t] = d.offsets[t][1];
		}
		return new MeanDistanceObjective(d.tracks(use), ox, oy, d.width, d.height, sigma, o.lambda);
	}

	@Override
	public Solution fit() {
		final ReprojectionProblem pr = problem;
		final boolean[] all = new boolean[pr.n];
		java.util.Arrays.fill(all, true);
		final MeanDistanceMinimizer.Result r = MeanDistanceMinimizer.minimise(objective(data, options, null),
			MeanDistanceMinimizer.defaultStarts());
		final double[] theta0 = pr.pack(pr.template, data.initialPlacements(pr.placement));
		final double[] rhoBefore = new double[pr.n];
		pr.evaluate(theta0, pr.unitWeights(), new double[4 * pr.n], null, rhoBefore);
		final List<String> warnings = new ArrayList<>();
		final double dist = Math.hypot(r.cx * 0.5 * data.width, r.cy * 0.5 * data.height);
		if (dist > Math.max(data.width, data.height)) warnings.add(String.format(java.util.Locale.ROOT, "the centre " +
			"ended %.0f px from the tile middle: the collapse of the report's objective (D shrinks in undistorted " +
			"space); use --regularizer r2 or the reprojection objective", dist));
		if (!r.converged) warnings.add("Nelder-Mead stopped at its evaluation limit before converging");
		return new Solution(withModel(r), all, rhoBefore, false, r.meanD, warnings);
	}

	/** Refit on a subset (k-fold): the model part changes, the offsets stay. */
	@Override
	public double[] refit(final boolean[] train, final Solution full) {
		return withModel(MeanDistanceMinimizer.minimise(objective(data, options, train), MeanDistanceMinimizer
			.defaultStarts()));
	}

	/** The parameter vector of the minimiser's (k, cx, cy) with the initial placements. */
	private double[] withModel(final MeanDistanceMinimizer.Result r) {
		final double[] theta = problem.pack(problem.template, data.initialPlacements(problem.placement));
		theta[0] = r.k;
		theta[1] = r.cx;
		theta[2] = r.cy;
		return theta;
	}
}
