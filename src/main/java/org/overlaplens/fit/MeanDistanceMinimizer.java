package org.overlaplens.fit;

import java.util.List;

import org.apache.commons.math3.exception.TooManyEvaluationsException;
import org.apache.commons.math3.optim.InitialGuess;
import org.apache.commons.math3.optim.MaxEval;
import org.apache.commons.math3.optim.PointValuePair;
import org.apache.commons.math3.optim.nonlinear.scalar.GoalType;
import org.apache.commons.math3.optim.nonlinear.scalar.ObjectiveFunction;
import org.apache.commons.math3.optim.nonlinear.scalar.noderiv.NelderMeadSimplex;
import org.apache.commons.math3.optim.nonlinear.scalar.noderiv.SimplexOptimizer;
import org.overlaplens.util.Cancellation;
import org.overlaplens.util.Parallel;

/**
 * Minimises the report's mean-distance objective ({@link MeanDistanceObjective}) by Nelder-Mead (Commons Math
 * SimplexOptimizer + NelderMeadSimplex) over the normalised (k, cx, cy) from several starts; the best
 * end point wins. Normalising matters: K ~ 1e-11 px^-2 beside a centre ~ 6e3 px gives a simplex
 * nothing to work with, while k = K R^2 and the centre in half-tile units are all of order 0.01-1.
 */
public final class MeanDistanceMinimizer {

	/** One minimisation's outcome, normalised parameters. */
	public static final class Result {
		public final double k, cx, cy, meanD, objective;
		public final boolean converged;
		public final int evaluations;

		Result(final double[] p, final double meanD, final double objective, final boolean converged,
			final int evaluations)
		{
			this.k = p[0];
			this.cx = p[1];
			this.cy = p[2];
			this.meanD = meanD;
			this.objective = objective;
			this.converged = converged;
			this.evaluations = evaluations;
		}
	}

	static final double[] STEPS = { 2e-3, 0.1, 0.1 };
	public static final int MAX_EVAL = 3000;

	private MeanDistanceMinimizer() {}

	/** The default starts: no distortion, centre at the middle, and slight barrel / pincushion. */
	public static double[][] defaultStarts() {
		return new double[][] { { 0, 0, 0 }, { 5e-3, 0.2, -0.2 }, { -5e-3, -0.2, 0.2 } };
	}

	public static Result minimise(final MeanDistanceObjective f, final double[][] starts) {
		return minimise(f, starts, null);
	}

	/**
	 * As {@link #minimise(MeanDistanceObjective, double[][])}, the starts run side by side on parallel (null:
	 * one after the other). Each run has its own copy of the objective and the best is chosen in start order,
	 * so the result does not depend on the threads.
	 */
	public static Result minimise(final MeanDistanceObjective f, final double[][] starts, final Parallel parallel) {
		final Result[] runs = new Result[starts.length];
		if (parallel == null || starts.length < 2) for (int i = 0; i < starts.length; i++) runs[i] = once(f, starts[i]);
		else {
			// one chunk per start; the first keeps f, the others a copy (the objective's scratch is per thread)
			final List<Result> r = parallel.mapChunks(starts.length, starts.length, (i, end) -> once(i == 0 ? f : f
				.withOffsets(f.ox, f.oy), starts[i]));
			for (int i = 0; i < starts.length; i++) runs[i] = r.get(i);
		}
		Result best = null;
		int evals = 0;
		for (final Result r : runs) {
			evals += r.evaluations;
			if (best == null || r.objective < best.objective || !Double.isFinite(best.objective)) best = r;
		}
		return new Result(new double[] { best.k, best.cx, best.cy }, best.meanD, best.objective, best.converged,
			evals);
	}

	static Result once(final MeanDistanceObjective f, final double[] start) {
		final double[] bestP = start.clone();
		final double[] bestV = { f.value(start[0], start[1], start[2]) };
		final int[] count = { 1 };
		final ObjectiveFunction fn = new ObjectiveFunction(p -> {
			count[0]++;
			Cancellation.check(); // a user's stop between evaluations (Fiji's cancel)
			final double v = f.value(p[0], p[1], p[2]);
			if (v < bestV[0]) {
				bestV[0] = v;
				System.arraycopy(p, 0, bestP, 0, 3);
			}
			return Double.isFinite(v) ? v : Double.MAX_VALUE;
		});
		boolean converged = true;
		try {
			final SimplexOptimizer opt = new SimplexOptimizer(1e-9, 1e-12);
			final PointValuePair pv = opt.optimize(new MaxEval(MAX_EVAL), fn, GoalType.MINIMIZE,
				new InitialGuess(start), new NelderMeadSimplex(STEPS));
			if (pv.getValue() < bestV[0]) {
				bestV[0] = pv.getValue();
				System.arraycopy(pv.getPoint(), 0, bestP, 0, 3);
			}
		}
		catch (final TooManyEvaluationsException e) {
			converged = false;
		}
		return new Result(bestP, f.meanD(bestP[0], bestP[1], bestP[2]), bestV[0], converged, count[0]);
	}
}
