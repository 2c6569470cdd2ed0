package org.overlaplens.fit;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;

import org.overlaplens.OverlapLensException;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.LensFamily;
import org.overlaplens.model.LensModel;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.util.Parallel;

/**
 * Estimates a lens correction and the tile placements from pairwise matches: the entry point of fit/. It
 * checks and indexes the matches ({@link DegenerateMatches}, {@link IndexedMatches}), builds the
 * {@link ReprojectionProblem} of the model family, runs the chosen {@link Estimator} (the raw-pixel
 * reprojection objective by robust Levenberg-Marquardt, {@link ReprojectionEstimator}, or the report's
 * mean-distance objective by Nelder-Mead, {@link MeanDistanceEstimator}) and summarises its solution
 * ({@link FitSummary}); under {@code --model auto} (or {@code --tile-model auto}) {@link ModelSelection}
 * does so for every candidate and chooses by spatial cross-validation; {@code --model smooth} is the penalised
 * polynomial of {@link SmoothField}.
 */
public final class LensEstimator {

	private LensEstimator() {}

	/**
	 * Fits options.model (or every family under "auto") to the matches.
	 *
	 * @param matches pairwise correspondences in raw pixels; gross outliers are expected
	 * @param tileSizes {w, h} per tile id (one camera: all equal)
	 * @param initialOffsets montage position of each tile's origin (e.g. from the TrakEM2 project); the
	 *          paper objective keeps them, the default estimates all but the fixed tile's
	 * @param fixedTile the tile whose placement fixes the gauge
	 * @throws OverlapLensException for too few matches (with counts and the pair that lacks them), an
	 *           unknown option, a folding or diverged model
	 */
	public static LensFit estimate(final List<PointMatch> matches, final Map<String, int[]> tileSizes,
		final Map<String, double[]> initialOffsets, final String fixedTile, final FitOptions options)
	{
		return estimate(matches, tileSizes, initialOffsets, fixedTile, java.util.Collections.<String> emptyList(),
			options);
	}

	/**
	 * The same over several montages of one camera that no match links (e.g. the layers of a project): one
	 * model, and each montage's gauge fixed by one of its tiles, {@code fixedTile} or one of {@code alsoFixed},
	 * whose placements stay at their initial offsets.
	 */
	public static LensFit estimate(final List<PointMatch> matches, final Map<String, int[]> tileSizes,
		final Map<String, double[]> initialOffsets, final String fixedTile, final java.util.Collection<String> alsoFixed,
		final FitOptions options)
	{
		final List<String> notes = new ArrayList<>();
		final List<PointMatch> distinct = DegenerateMatches.distinct(matches, notes);
		DegenerateMatches.refuseIdenticalPairs(distinct);
		final IndexedMatches data;
		try {
			data = IndexedMatches.of(distinct, tileSizes, initialOffsets, fixedTile, alsoFixed);
		}
		catch (final OverlapLensException e) {
			if (distinct.size() == matches.size()) throw e;
			throw new OverlapLensException(e.kind(), e.getMessage() + " (" + (matches.size() - distinct.size()) + " of the " +
				matches.size() + " matches are " + DegenerateMatches.REPEATS + ", counted once)");
		}
		data.repeats = matches.size() - distinct.size();
		data.notes.addAll(notes);
		try (Parallel parallel = new Parallel(options.threads)) {
			final LensFit fit = options.prior != null ? PriorFit.fit(data, options, parallel) : options.model == ModelChoice.AUTO || options.tileModelAuto ? ModelSelection.choose(data,
				options, parallel) : options.model == ModelChoice.SMOOTH ? fitSmooth(data, options, parallel) : fitFamily(
					data, options, options.model.family(), null, options.folds, parallel);
			// per match, for matches.csv: looked up by the caller's match objects (repeats included)
			fit.matchResiduals = fit.matchResiduals.of(distinct);
			return fit;
		}
	}

	/** The identity model of a family. */
	public static LensModel template(final LensFamily family, final int width, final int height, final int degree) {
		return family.identity(width, height, degree);
	}

	/** One family; start = the model's initial normalised parameters (null: the identity). */
	static LensFit fitFamily(final IndexedMatches d, final FitOptions o, final LensFamily family, final double[] start,
		final int folds, final Parallel parallel)
	{
		final ReprojectionProblem pr = new ReprojectionProblem(d, template(family, d.width, d.height, o.degree),
			o.tileModel);
		d.requireEnough(pr.parameterCount(), family.toString(), o.tileModel.label());
		final Estimator e = estimator(d, pr, o, start, family, parallel);
		final Solution s = e.fit();
		final LensFit fit = FitSummary.of(d, pr, e, s, folds, o.seed);
		fit.matchResiduals = MatchResiduals.at(pr, s);
		return fit;
	}

	/** --model smooth: the penalised polynomial of --degree, its weight by spatial CV unless --bending-lambda. */
	static LensFit fitSmooth(final IndexedMatches d, final FitOptions o, final Parallel parallel) {
		final SpatialFolds folds = Double.isNaN(o.bendingLambda) ? SpatialFolds.of(d, ModelSelection.BLOCKS) : null;
		final SmoothField s = SmoothField.fit(d, o, parallel, o.tileModel, o.degree, folds);
		final LensFit fit = FitSummary.of(d, s.problem, s.estimator, s.solution, o.folds, o.seed);
		fit.matchResiduals = MatchResiduals.at(s.problem, s.solution);
		return fit;
	}

	/** The estimator options.objective names. */
	static Estimator estimator(final IndexedMatches d, final ReprojectionProblem pr, final FitOptions o,
		final double[] start, final LensFamily family, final Parallel parallel)
	{
		if (o.objective == Objective.PAPER) return new MeanDistanceEstimator(d, pr, o);
		return new ReprojectionEstimator(d, pr, o, start, family.toString(), parallel);
	}
}
