package org.overlaplens.fit;

import java.util.Locale;

import org.overlaplens.OverlapLensException;
import org.overlaplens.model.BendingEnergy;
import org.overlaplens.model.PolynomialModel;
import org.overlaplens.model.TilePlacement;
import org.overlaplens.util.Parallel;

/**
 * {@code --model smooth} (issue 15 item 3's smooth regularised field): the polynomial of degree --degree with
 * a bending-energy penalty over the whole tile ({@link BendingEnergy}, of order {@link #ORDER}), lambda c^T B c
 * added to the reprojection cost. The overlap strips see high-order content near the tile's edges; a free polynomial of high
 * degree fits it and extrapolates wildly into the interior, which no match observes. The penalty makes the
 * interior as smooth as the data allow, and the written correction stays a plain polynomial (result.json's
 * model type "polynomial", read back by apply and Fiji as any other).
 * <p>
 * The weight is chosen by the spatial cross-validation of {@code --model auto} ({@link SpatialFolds}): a robust
 * fit at the smallest weight of {@link #GRID} fixes the inliers, then for each weight a least-squares refit on
 * them and one per fold; the score is the mean over folds of the capped held-out mean square, as
 * {@link ModelSelection} scores candidates. Of the weights whose score is within one standard error of the best
 * score, the largest (the smoothest field) is taken. {@code --bending-lambda} names the relative weight instead.
 */
final class SmoothField {

	/** Relative weights tried ({@link BendingPenalty}): eight, a factor 10 apart. */
	static final double[] GRID = { 1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1 };
	/**
	 * Order of the penalty's semi-norm ({@link BendingEnergy#matrix(PolynomialModel, int)}): 3, the integral of the
	 * squared third derivatives, which leaves quadratic fields free and shrinks the cubic and higher terms. Measured
	 * (docs/method.md): the thin-plate energy (order 2) shrinks the lens's real curvature and reaches only 0.14 px
	 * over the tile where the cubic polynomial reaches 0.061 px; order 3 reaches 0.058 px; order 4 (cubics free)
	 * tends to the cubic itself as its weight grows.
	 */
	static final int ORDER = 3;
	/** The candidate's name in result.json's model_choice and the messages. */
	static final String NAME = "smooth";

	/** The chosen weight's problem (penalised, carrying its {@link BendingPenalty}), estimator and solution. */
	final ReprojectionProblem problem;
	final Estimator estimator;
	final Solution solution;

	private SmoothField(final ReprojectionProblem problem, final Estimator estimator, final Solution solution) {
		this.problem = problem;
		this.estimator = estimator;
		this.solution = solution;
	}

	/**
	 * The smooth field of the given degree and placement.
	 *
	 * @param folds the spatial CV's folds, used when o.bendingLambda is NaN (the weight by CV)
	 */
	static SmoothField fit(final IndexedMatches data, final FitOptions o, final Parallel parallel,
		final TilePlacement placement, final int degree, final SpatialFolds folds)
	{
		if (o.objective != Objective.REPROJECTION) throw OverlapLensException.badOption("--model " + NAME +
			" needs the reprojection objective");
		final PolynomialModel template = PolynomialModel.identity(data.width, data.height, degree);
		final ReprojectionProblem base = new ReprojectionProblem(data, template, placement);
		data.requireEnough(base.parameterCount(), NAME, placement.label());
		final double[][] b = BendingEnergy.matrix(template, ORDER);
		final double unit = unit(data, base, b, parallel);
		if (!Double.isNaN(o.bendingLambda)) {
			final double lambda = o.bendingLambda * unit;
			final ReprojectionProblem pr = base.penalised(scaled(b, lambda), new BendingPenalty(o.bendingLambda, lambda,
				BendingPenalty.BY_OPTION, Double.NaN, Double.NaN, new double[0], new double[0], new double[0]));
			return finish(data, pr, new ReprojectionEstimator(data, pr, o, null, NAME, parallel).fit(), o, parallel);
		}
		if (folds == null || folds.folds() < 2) throw new OverlapLensException("the matches fall in fewer than 2 of " +
			"the " + ModelSelection.BLOCKS + " x " + ModelSelection.BLOCKS + " blocks of the tile: the bending weight " +
			"cannot be cross-validated; name it (--bending-lambda)");
		// the inliers: a robust fit at the smallest weight (nearly the free polynomial, its null directions pinned)
		final ReprojectionProblem first = base.penalised(scaled(b, GRID[0] * unit), null);
		final Solution robust = new ReprojectionEstimator(data, first, o, null, NAME, parallel).fit();
		final double cap = o.rejectSigma * sigma(first, robust);
		final int k = GRID.length;
		final double[] score = new double[k], se = new double[k];
		final Solution[] sol = new Solution[k];
		final double[][][] held = new double[k][][];
		Solution previous = robust;
		final double[][] starts = new double[folds.folds()][];
		for (int g = 0; g < k; g++) {
			final ReprojectionProblem pr = base.penalised(scaled(b, GRID[g] * unit), null);
			final Estimator e = new ReprojectionEstimator(data, pr, o, null, NAME, parallel);
			sol[g] = new Solution(e.refit(robust.inlier, previous), robust.inlier, robust.rhoBefore, true, Double.NaN,
				robust.warnings);
			held[g] = folds.heldOutResiduals(pr, e, sol[g], String.format(Locale.ROOT, "%s (lambda %.0e)", NAME, GRID[g]), starts);
			final double[] s = score(held[g], cap);
			score[g] = s[0];
			se[g] = s[1];
			previous = sol[g];
		}
		int best = 0;
		for (int g = 1; g < k; g++) if (score[g] < score[best]) best = g;
		int pick = best;
		for (int g = best + 1; g < k; g++) if (score[g] - score[best] <= se[best]) pick = g;
		final double[] rms = new double[k];
		for (int g = 0; g < k; g++) rms[g] = Math.sqrt(score[g]);
		final double lambda = GRID[pick] * unit;
		final ReprojectionProblem pr = base.penalised(scaled(b, lambda), new BendingPenalty(GRID[pick], lambda,
			BendingPenalty.BY_CV, Double.NaN, Double.NaN, GRID.clone(), rms, se));
		return finish(data, pr, sol[pick], o, parallel);
	}

	/** The effective parameters and the penalty's bias at the solution, recorded in the problem's penalty. */
	private static SmoothField finish(final IndexedMatches data, final ReprojectionProblem pr, final Solution s,
		final FitOptions o, final Parallel parallel)
	{
		final double[] weight = new double[pr.n];
		for (int i = 0; i < pr.n; i++) weight[i] = s.inlier[i] ? 1 : 0;
		final int p = pr.parameterCount(), nm = pr.modelCount();
		final double[][] penalised = new double[p][p];
		new NormalEquations(pr, weight, parallel).at(s.theta, penalised, new double[p]);
		final double[][] inverse = new Covariance(penalised).inverse;
		// the data's own J^T J: the penalised one less lambda B (same bits as a pass without the penalty up to
		// rounding, at half the cost)
		double edf = 0, edfModel = 0;
		for (int a = 0; a < p; a++) {
			double t = 0;
			for (int c = 0; c < p; c++) {
				final double pac = a <= c ? penalised[a][c] : penalised[c][a];
				final double data0 = pac - (a < nm && c < nm ? pr.penalty[a][c] : 0);
				t += inverse[a][c] * data0;
			}
			edf += t;
			if (a < nm) edfModel += t;
		}
		// the penalty's bias, which the uncertainty includes (PenaltyBias); none at weight 0 (the free polynomial)
		final PenaltyBias bias = pr.bending.relative > 0 ? PenaltyBias.at(inverse, pr.penalty, s.theta) : null;
		final ReprojectionProblem out = pr.penalised(pr.penalty, pr.bending.atSolution(edf, edfModel, bias));
		return new SmoothField(out, new ReprojectionEstimator(data, out, o, null, NAME, parallel), s);
	}

	/** lambda's unit: trace of J^T J's model block at the start (identity, initial placements) over trace(B). */
	static double unit(final IndexedMatches data, final ReprojectionProblem base, final double[][] b,
		final Parallel parallel)
	{
		final int p = base.parameterCount();
		final double[][] jtj = new double[p][p];
		new NormalEquations(base, base.unitWeights(), parallel).at(base.pack(base.template, data.initialPlacements(
			base.placement)), jtj, new double[p]);
		double ta = 0, tb = 0;
		for (int a = 0; a < b.length; a++) {
			ta += jtj[a][a];
			tb += b[a][a];
		}
		return ta / tb;
	}

	/** The residual noise per coordinate on the inliers (as FitSummary's, floored). */
	static double sigma(final ReprojectionProblem pr, final Solution s) {
		final double[] rho = new double[pr.n];
		pr.evaluate(s.theta, pr.unitWeights(), new double[4 * pr.n], null, rho);
		double ss = 0;
		int n = 0;
		for (int i = 0; i < pr.n; i++) if (s.inlier[i]) {
			ss += rho[i] * rho[i];
			n++;
		}
		final double floor = ReprojectionEstimator.NOISE_FLOOR;
		return Math.sqrt(Math.max(ss / Math.max(1, 2 * n - pr.parameterCount()), floor * floor));
	}

	/** {mean over folds of the capped held-out mean square, its standard error (spread over sqrt(folds))}. */
	static double[] score(final double[][] held, final double cap) {
		final double[] f = SpatialFolds.cappedMeanSquares(held, cap);
		return new double[] { SpatialFolds.mean(f), SpatialFolds.standardError(f) };
	}

	static double[][] scaled(final double[][] b, final double lambda) {
		final double[][] out = new double[b.length][b.length];
		for (int i = 0; i < b.length; i++) for (int j = 0; j < b.length; j++) out[i][j] = lambda * b[i][j];
		return out;
	}
}
