package org.overlaplens.fit;

import java.util.ArrayList;
import java.util.Arrays;

import org.overlaplens.model.LensModel;
import org.overlaplens.util.Parallel;

/**
 * The default estimator: the raw-pixel reprojection objective ({@link ReprojectionProblem}) with all
 * placements but the fixed tiles' estimated jointly with the model by Levenberg-Marquardt
 * ({@link LevenbergMarquardt}, analytic Jacobian), Huber weights and MAD-based outlier rejection, then a
 * plain least-squares pass on the inliers (the solution the covariance is computed at).
 */
final class ReprojectionEstimator implements Estimator {

	/** Rayleigh median / sigma: the median of a 2-D residual's length is 1.1774 sigma per coordinate. */
	static final double RAYLEIGH_MEDIAN = Math.sqrt(2 * Math.log(2));

	/**
	 * Least residual noise (px per coordinate) the fit believes: the floor of the robust scale (outlier
	 * threshold, Huber corner) and of the noise estimate behind the standard errors. SIFT's sub-pixel
	 * positions come from a 3x3 quadratic fit of the difference of Gaussians: on a noise-free 8-bit synth
	 * montage ({@code synth --noise 0 --tile 1024}) the fitted matches still scatter by 0.061 px per
	 * coordinate (0.21 px with the default --noise 0.02). A scale far below that can only come from
	 * data that were not measured independently (duplicated images or rows); with the floor a 4-sigma
	 * threshold of 0.2 px still keeps every real match, and no standard error assumes better than 0.05 px.
	 */
	static final double NOISE_FLOOR = 0.05;

	private final IndexedMatches data;
	private final ReprojectionProblem problem;
	private final FitOptions options;
	/** The model's initial normalised parameters; null: the identity. */
	private final double[] start;
	private final String family;
	private final Parallel parallel;

	/**
	 * @param start the model's initial normalised parameters (null: the identity)
	 * @param family the family's name for the messages
	 */
	ReprojectionEstimator(final IndexedMatches data, final ReprojectionProblem problem, final FitOptions options,
		final double[] start, final String family, final Parallel parallel)
	{
		this.data = data;
		this.problem = problem;
		this.options = options;
		this.start = start;
		this.family = family;
		this.parallel = parallel;
	}

	@Override
	public String objective() {
		return Objective.REPROJECTION.toString();
	}

	@Override
	public Solution fit() {
		final ReprojectionProblem pr = problem;
		final FitOptions o = options;
		final LensModel t = pr.template;
		final double[] ones = pr.unitWeights();
		final double[] theta00 = pr.pack(t, data.initialPlacements(pr.placement));
		final double[] rho = new double[pr.n];
		pr.evaluate(theta00, ones, new double[4 * pr.n], null, rho);
		final double[] rhoBefore = rho.clone();
		final double[] theta0 = start == null ? theta00 : pr.pack(t.withParameters(start), data.initialPlacements(
			pr.placement));
		if (start != null) pr.evaluate(theta0, ones, new double[4 * pr.n], null, rho);
		// Robust rounds: Huber weights from the current residuals, then (from round 1) rejection.
		final double[] weight = new double[pr.n];
		double[] theta = theta0;
		boolean[] inlier = new boolean[pr.n];
		Arrays.fill(inlier, true);
		for (int round = 0; round < o.maxRobustRounds; round++) {
			final double sigma = robustSigma(rho);
			final boolean[] next = new boolean[pr.n];
			for (int i = 0; i < pr.n; i++) {
				next[i] = round == 0 || rho[i] <= o.rejectSigma * sigma;
				final double hub = o.huberSigma * sigma;
				weight[i] = next[i] ? (rho[i] > hub ? hub / rho[i] : 1) : 0;
			}
			// settled when (almost) no match changes sides: borderline points may flip forever
			int changed = 0;
			for (int i = 0; i < pr.n; i++) if (next[i] != inlier[i]) changed++;
			if (round > 1 && changed <= Math.max(1, pr.n / 1000)) break;
			inlier = next;
			theta = minimize(weight, theta);
			pr.evaluate(theta, ones, new double[4 * pr.n], null, rho);
		}
		final double sigma = robustSigma(rho);
		int nIn = 0;
		for (int i = 0; i < pr.n; i++) {
			inlier[i] = rho[i] <= o.rejectSigma * sigma;
			weight[i] = inlier[i] ? 1 : 0;
			if (inlier[i]) nIn++;
		}
		data.requireInliers(nIn, pr.parameterCount(), family);
		theta = minimize(weight, theta);
		return new Solution(theta, inlier, rhoBefore, true, Double.NaN, new ArrayList<>());
	}

	@Override
	public Estimator serial() {
		return parallel == null ? this : new ReprojectionEstimator(data, problem, options, start, family, null);
	}

	/** Least squares on the training matches, from the full fit's solution (the outliers stay out). */
	@Override
	public double[] refit(final boolean[] train, final Solution full) {
		final double[] weight = new double[problem.n];
		for (int i = 0; i < weight.length; i++) weight[i] = train[i] ? 1 : 0;
		return minimize(weight, full.theta);
	}

	/** Levenberg-Marquardt from theta0 with these weights. */
	private double[] minimize(final double[] weight, final double[] theta0) {
		return LevenbergMarquardt.minimize(new NormalEquations(problem, weight, parallel), theta0);
	}

	/** The residuals' robust scale per coordinate, from their median, not below {@link #NOISE_FLOOR}. */
	static double robustSigma(final double[] rho) {
		return Math.max(NOISE_FLOOR, ResidualStats.median(rho) / RAYLEIGH_MEDIAN);
	}
}
