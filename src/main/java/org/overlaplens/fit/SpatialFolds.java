package org.overlaplens.fit;

import java.util.Locale;

import org.overlaplens.OverlapLensException;

/**
 * The folds of the spatial cross-validation behind {@code --model auto} (issue 15 item 3): the tile is cut
 * into a blocks x blocks grid in tile (camera) coordinates, and fold k holds out every match with either end
 * inside block k, in whichever tiles. All tiles share one lens, so a held-out block is a region of the camera
 * frame without any data: the refit has to extrapolate into it, which is what a correction does over the
 * tile's interior, and which k-fold over matches ({@link KFold}) cannot test (its held-out matches lie in the
 * same overlap strips as the training ones). Blocks that no match touches (e.g. the middle of a tile whose
 * overlaps are narrow) hold out nothing and are no fold. No random choice: the folds follow from the data.
 */
final class SpatialFolds {

	/** Blocks per side of the tile. */
	final int blocks;
	/** Per fold (non-empty block), per match: held out. */
	final boolean[][] heldOut;
	/** Per fold, the block it holds out as {column, row}. */
	final int[][] block;

	private SpatialFolds(final int blocks, final boolean[][] heldOut, final int[][] block) {
		this.blocks = blocks;
		this.heldOut = heldOut;
		this.block = block;
	}

	/** The folds of matches in w x h tiles; a match is held out when either end falls in the block. */
	static SpatialFolds of(final IndexedMatches d, final int blocks) {
		return of(d.xa, d.ya, d.xb, d.yb, d.width, d.height, blocks);
	}

	static SpatialFolds of(final double[] xa, final double[] ya, final double[] xb, final double[] yb, final int width,
		final int height, final int blocks)
	{
		if (blocks < 2) throw new IllegalArgumentException("spatial cross-validation needs at least 2 x 2 blocks");
		final int n = xa.length, nb = blocks * blocks;
		final boolean[][] all = new boolean[nb][n];
		final int[] count = new int[nb];
		for (int i = 0; i < n; i++) {
			final int a = index(xa[i], ya[i], width, height, blocks), b = index(xb[i], yb[i], width, height, blocks);
			all[a][i] = true;
			all[b][i] = true;
			count[a]++;
			if (b != a) count[b]++;
		}
		int folds = 0;
		for (final int c : count) if (c > 0) folds++;
		final boolean[][] held = new boolean[folds][];
		final int[][] block = new int[folds][];
		for (int k = 0, f = 0; k < nb; k++) if (count[k] > 0) {
			held[f] = all[k];
			block[f++] = new int[] { k % blocks, k / blocks };
		}
		return new SpatialFolds(blocks, held, block);
	}

	int folds() {
		return heldOut.length;
	}

	/**
	 * Per fold: the estimator refitted on the solution's inliers outside the block (from the solution), the
	 * held-out matches' residuals in match order (the same matches for every candidate).
	 *
	 * @param label the candidate, for the message when a fold leaves too few matches to refit
	 */
	double[][] heldOutResiduals(final ReprojectionProblem pr, final Estimator estimator, final Solution solution,
		final String label)
	{
		return heldOutResiduals(pr, estimator, solution, label, null);
	}

	/**
	 * The same, each fold's refit started from starts[f] when that is not null (a neighbouring problem's refit of
	 * the same fold: {@link SmoothField}'s weights), and its result stored there when starts is not null.
	 */
	double[][] heldOutResiduals(final ReprojectionProblem pr, final Estimator estimator, final Solution solution,
		final String label, final double[][] starts)
	{
		return heldOutResiduals(pr, estimator, solution, label, starts, null);
	}

	/**
	 * The same with the folds refitted side by side on parallel's threads (null: one after the other), each
	 * fold's passes on its own thread ({@link Estimator#serial}): the same bits for any thread count.
	 */
	double[][] heldOutResiduals(final ReprojectionProblem pr, final Estimator estimator, final Solution solution,
		final String label, final double[][] starts, final org.overlaplens.util.Parallel parallel)
	{
		final int need = Math.max(10, pr.parameterCount() + 5);
		for (int f = 0; f < folds(); f++) {
			int nTrain = 0;
			for (int i = 0; i < pr.n; i++) if (solution.inlier[i] && !heldOut[f][i]) nTrain++;
			if (nTrain < need) throw new OverlapLensException(String.format(Locale.ROOT, "too few matches outside " +
				"block (%d, %d) of the tile to refit the %s model: %d, need %d", block[f][0], block[f][1], label, nTrain,
				need));
		}
		final Estimator e = parallel == null ? estimator : estimator.serial();
		final org.overlaplens.util.Parallel.RangeTask<double[]> fold = (f, end) -> {
			final boolean[] out = heldOut[f], train = new boolean[pr.n];
			int nHeld = 0;
			for (int i = 0; i < pr.n; i++) {
				train[i] = solution.inlier[i] && !out[i];
				if (out[i]) nHeld++;
			}
			final Solution from = starts == null || starts[f] == null ? solution : new Solution(starts[f], solution.inlier,
				solution.rhoBefore, solution.placementsEstimated, solution.meanDistance, solution.warnings);
			final double[] theta = e.refit(train, from);
			if (starts != null) starts[f] = theta;
			final double[] r = new double[4 * pr.n], rho = new double[pr.n];
			pr.evaluate(theta, pr.unitWeights(), r, null, rho);
			final double[] h = new double[nHeld];
			for (int i = 0, k = 0; i < pr.n; i++) if (out[i]) h[k++] = rho[i];
			return h;
		};
		final java.util.List<double[]> held = parallel == null ? null : parallel.mapChunks(folds(), folds(), fold);
		final double[][] out = new double[folds()][];
		for (int f = 0; f < out.length; f++) out[f] = held != null ? held.get(f) : fold.run(f, f + 1);
		return out;
	}

	/**
	 * Per fold, the mean square of the held-out residuals, each capped at cap (so that a gross outlier, wrong for
	 * every candidate alike, does not decide): the scores that --model auto and the smooth field's weight compare.
	 */
	static double[] cappedMeanSquares(final double[][] held, final double cap) {
		final double[] f = new double[held.length];
		for (int i = 0; i < held.length; i++) {
			double s = 0;
			for (final double v : held[i]) {
				final double c = Math.min(v, cap);
				s += c * c;
			}
			f[i] = s / held[i].length;
		}
		return f;
	}

	/** The mean of per-fold scores. */
	static double mean(final double[] foldScores) {
		double sum = 0;
		for (final double v : foldScores) sum += v;
		return sum / foldScores.length;
	}

	/** Standard error of that mean: the per-fold scores' standard deviation over sqrt(folds); 0 for one fold. */
	static double standardError(final double[] foldScores) {
		final int k = foldScores.length;
		if (k < 2) return 0;
		final double mean = mean(foldScores);
		double ss = 0;
		for (final double v : foldScores) ss += (v - mean) * (v - mean);
		return Math.sqrt(ss / (k - 1) / k);
	}

	/** The block (row-major index) of a point; points on or past the tile's edge go to the edge block. */
	static int index(final double x, final double y, final int width, final int height, final int blocks) {
		return cell(y, height, blocks) * blocks + cell(x, width, blocks);
	}

	private static int cell(final double v, final int size, final int blocks) {
		final int c = (int) Math.floor(v * blocks / size);
		return Math.max(0, Math.min(blocks - 1, c));
	}
}
