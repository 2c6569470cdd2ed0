package org.overlaplens.fit;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.overlaplens.OverlapLensException;
import org.overlaplens.model.LensFamily;
import org.overlaplens.model.TilePlacement;
import org.overlaplens.util.Parallel;

/**
 * {@code --model auto} and {@code --tile-model auto} (issue 15 items 3 and 5): the choice that targets the
 * whole tile, not the overlaps. Every candidate is fitted to all matches, then scored by spatial
 * cross-validation ({@link SpatialFolds}: each fold holds out a block of the camera frame, the refit must
 * extrapolate into it). The score of a candidate is the mean over folds of the held-out mean squared residual,
 * each residual capped at rejectSigma x the best candidate's noise sigma (so that gross outliers, wrong for
 * every candidate alike, do not decide; the fit's own outlier rejection uses the same threshold). The
 * held-out blocks lie in the overlaps, so the score cannot see how a candidate extrapolates into the tile's
 * interior, which no match observes: the tile score adds the variance the candidate's correction has over the
 * whole tile, TILE_VARIANCE_WEIGHT x (its {@link CorrectionUncertainty} rms)^2. The factor 2: a held-out residual
 * is the difference of two tiles' corrections, so its mean square carries twice a point's squared error, and the
 * uncertainty is a point's. (Measured on real TEMCA fields seen through 3x3 montages with 20% overlap: the CV
 * alone preferred a quartic, 0.17-0.23 px rms off over the tile with an uncertainty of 0.12 px, to a cubic 0.06-0.07
 * px off with 0.03 px; the tile score picks the cubic.) Then:
 * <ol>
 * <li>parsimony (the one-standard-error rule of cross-validation): of the candidates whose tile score is within
 * one standard error of the best tile score (the spread of the best's per-fold scores over sqrt(folds)), the one
 * with the fewest parameters wins; a tie in parameters goes to the lower tile score. The paired difference of two
 * candidates' scores is no better a yardstick here: every match is held out in up to two folds, and nested
 * families differ by amounts far below the noise but consistently over all folds;</li>
 * <li>but a candidate whose correction's uncertainty over the whole tile ({@link CorrectionUncertainty}, rms
 * modulo affine) is above {@link #UNCERTAINTY_LIMIT_PX} or above {@link #UNCERTAINTY_FRACTION} of the
 * correction's own rms size is refused: the data cannot tell its correction from a wrong one. When every
 * candidate within noise of the best is refused so (e.g. a cubic field seen only in 10% strips, or no
 * distortion at all), the best pinned of them (lowest uncertainty) is kept, and the {@link Verdict} speaks:
 * a biased family that is certain is never preferred to one that fits.</li>
 * </ol>
 * Candidates: division, division2, brown and the polynomial of every degree 2 .. --degree. Not the smooth field
 * ({@link SmoothField}, {@code --model smooth}): tried as a candidate on real TEMCA fields through 3x3 montages
 * with 20% overlap, it was chosen where the cubic was better (0.111 against 0.072 px rms over the tile) and
 * doubled the cost of the choice (its weight needs about 70 more refits). Under
 * --tile-model auto the placement (translation, rigid, similarity, affine) is chosen first the same way, with
 * the asked family (under --model auto: the polynomial of degree min(3, --degree), or division where no
 * placement carries that polynomial, e.g. on two tiles), then the model with that placement.
 */
final class ModelSelection {

	/** Blocks per side of the tile: 3 x 3, so a held-out block is a third of each overlap strip it meets. */
	static final int BLOCKS = 3;
	/** Largest rms uncertainty of an eligible correction over the tile (px). */
	static final double UNCERTAINTY_LIMIT_PX = 0.5;
	/** Largest rms uncertainty of an eligible correction as a fraction of its rms size (as Verdict's 3 x). */
	static final double UNCERTAINTY_FRACTION = 1.0 / 3;
	/** The family that chooses the placement under --model auto, and its highest degree. */
	static final int PLACEMENT_REFERENCE_DEGREE = 3;
	/** Weight of a candidate's squared uncertainty over the tile in its tile score (see the class comment). */
	static final double TILE_VARIANCE_WEIGHT = 2;

	private final IndexedMatches data;
	private final FitOptions options;
	private final Parallel parallel;
	private final SpatialFolds folds;
	/** Trials by label and placement: division2 starts from division's optimum, and no candidate runs twice. */
	private final Map<String, Trial> tried = new LinkedHashMap<>();

	/**
	 * sqrt(subsample / all matches): a candidate's uncertainty over the tile as its fit on all matches will have it
	 * (the covariance scales as 1 / n for matches spread as the stratified subsample keeps them), so that the tile
	 * score and the refusals judge what will be written; 1 without a subsample.
	 */
	private final double uncertaintyScale;

	private ModelSelection(final IndexedMatches data, final FitOptions options, final Parallel parallel,
		final int allMatches)
	{
		this.uncertaintyScale = Math.sqrt((double) data.ta.length / allMatches);
		this.data = data;
		this.options = options;
		this.parallel = parallel;
		this.folds = SpatialFolds.of(data, BLOCKS);
	}

	/** One fitted (or refused) candidate with its held-out residuals per fold. */
	private static final class Trial {
		final LensFamily family;
		final int degree;
		final TilePlacement placement;
		int parameters;
		ReprojectionProblem problem;
		Estimator estimator;
		Solution solution;
		LensFit fit;
		/** Per fold, the held-out matches' residuals in match order (the same matches for every candidate). */
		double[][] held;
		String refused;
		OverlapLensException.Kind refusedKind;
		/** Mean over folds of the capped held-out mean squared residual, and each fold's. */
		double score = Double.NaN;
		/** score + TILE_VARIANCE_WEIGHT x the correction's squared rms uncertainty over the tile: what decides. */
		double tileScore = Double.NaN;
		double[] foldScores;
		boolean withinNoise;

		Trial(final LensFamily family, final int degree, final TilePlacement placement) {
			this.family = family;
			this.degree = degree;
			this.placement = placement;
		}

		String label() {
			return family == LensFamily.POLYNOMIAL ? family + " d=" + degree : family.toString();
		}
	}

	/** The chosen fit, with result.json's model_choice and the candidates' figures. */
	static LensFit choose(final IndexedMatches all, final FitOptions o, final Parallel parallel) {
		if (o.objective != Objective.REPROJECTION) throw OverlapLensException.badOption((o.model == ModelChoice.AUTO ?
			"--model auto" : "--tile-model auto") + " needs the reprojection objective");
		// many tiles: choose on blocks spread over the layer, then fit the choice to all tiles (issue 32)
		final RepresentativeTiles sample = RepresentativeTiles.of(all);
		final IndexedMatches data = sample.matches;
		// many matches: choose on a stratified subsample, then fit the chosen candidate on all (MatchSubsample)
		final int[] rows = MatchSubsample.rows(data, BLOCKS, o.seed);
		final ModelSelection m = new ModelSelection(rows == null ? data : data.subset(rows), o, parallel, data.ta.length);
		if (m.folds.folds() < 2) throw new OverlapLensException("the matches fall in fewer than 2 of the " + BLOCKS +
			" x " + BLOCKS + " blocks of the tile: no spatial cross-validation is possible; name a model (--model)");
		ModelChoiceRecord.Stage placementStage = null, modelStage = null;
		TilePlacement placement = o.tileModel;
		Trial chosen = null;
		if (o.tileModelAuto) {
			final boolean auto = o.model == ModelChoice.AUTO;
			final LensFamily ref = auto ? LensFamily.POLYNOMIAL : o.model.family();
			final int degree = auto ? Math.min(PLACEMENT_REFERENCE_DEGREE, o.degree) : o.degree;
			List<Trial> ts = new ArrayList<>();
			for (final TilePlacement p : TilePlacement.values()) ts.add(new Trial(ref, degree, p));
			ts = m.trials(ts);
			try {
				placementStage = m.decide(ts);
			}
			catch (final OverlapLensException e) {
				// under the defaults: few tiles (e.g. two) may not carry the cubic with any placement; the simplest
				// family chooses the placement then (a named family's failure stays the user's answer)
				if (!auto) throw e;
				ts = new ArrayList<>();
				for (final TilePlacement p : TilePlacement.values()) ts.add(new Trial(LensFamily.DIVISION, o.degree, p));
				ts = m.trials(ts);
				placementStage = m.decide(ts);
			}
			chosen = ts.get(placementStage.chosen);
			placement = chosen.placement;
		}
		if (o.model == ModelChoice.AUTO) {
			List<Trial> ts = new ArrayList<>();
			for (final LensFamily f : LensFamily.values()) {
				if (f != LensFamily.POLYNOMIAL) ts.add(new Trial(f, o.degree, placement));
				else for (int d = 2; d <= Math.max(2, o.degree); d++) ts.add(new Trial(f, d, placement));
			}
			ts = m.trials(ts);
			modelStage = m.decide(ts);
			chosen = ts.get(modelStage.chosen);
		}
		final LensFit fit;
		if (sample.all()) {
			if (rows != null) chosen = m.refitOnAll(chosen, data);
			fit = o.folds >= 2 ? FitSummary.of(data, chosen.problem, chosen.estimator, chosen.solution, o.folds, o.seed) :
				rows == null ? chosen.fit : FitSummary.of(data, chosen.problem, chosen.estimator, chosen.solution, 0, o.seed);
			fit.matchResiduals = MatchResiduals.at(chosen.problem, chosen.solution);
		}
		else {
			final FitOptions named = o.copy();
			named.tileModel = chosen.placement;
			named.degree = chosen.degree;
			fit = LensEstimator.fitFamily(all, named, chosen.family, null, o.folds, parallel);
		}
		final ModelChoiceRecord record = new ModelChoiceRecord(BLOCKS, m.folds.folds(), placementStage, modelStage,
			sample.all() ? null : sample.toJson());
		record.matchesUsed = m.data.ta.length;
		record.matchesTotal = data.ta.length;
		return fit.withChoice(modelStage == null ? fit.candidates : m.candidates(modelStage), record);
	}

	/**
	 * The chosen candidate fitted on all matches, started from its optimum on the subsample (a few iterations
	 * instead of a fit from the identity).
	 */
	private Trial refitOnAll(final Trial chosen, final IndexedMatches all) {
		final Trial t = new Trial(chosen.family, chosen.degree, chosen.placement);
		t.problem = new ReprojectionProblem(all, LensEstimator.template(t.family, all.width, all.height, t.degree),
			t.placement);
		t.parameters = t.problem.parameterCount();
		t.estimator = LensEstimator.estimator(all, t.problem, options, chosen.fit.model.parameters(), t.family, parallel);
		t.solution = t.estimator.fit();
		return t;
	}

	/**
	 * The candidates, each fitted once (a candidate tried before is that trial), side by side on the threads: each
	 * fit's passes on its own thread, so the same bits for any thread count. division2 after division, from its
	 * optimum.
	 */
	private List<Trial> trials(final List<Trial> wanted) {
		final List<Trial> out = new ArrayList<>(), fresh = new ArrayList<>(), nested = new ArrayList<>();
		for (final Trial w : wanted) {
			final String key = w.label() + "/" + w.placement;
			final Trial t = tried.computeIfAbsent(key, k -> w);
			out.add(t);
			if (t != w || fresh.contains(t) || nested.contains(t)) continue;
			(t.family == LensFamily.DIVISION2 ? nested : fresh).add(t);
		}
		for (final List<Trial> batch : java.util.Arrays.asList(fresh, nested))
			parallel.mapChunks(batch.size(), batch.size(), (i, end) -> {
				fit(batch.get(i));
				return null;
			});
		return out;
	}

	/** Fits a trial on the matches, or records why it was refused. */
	private void fit(final Trial t) {
		final LensFamily family = t.family;
		final TilePlacement placement = t.placement;
		try {
			// division2 nests division: start it from division's optimum (K2 = 0), which saves the slow crawl
			// along its nearly degenerate K1-K2 valley
			double[] start = null;
			final Trial division = tried.get(LensFamily.DIVISION + "/" + placement);
			if (family == LensFamily.DIVISION2 && division != null && division.fit != null) {
				final double[] p = division.fit.model.parameters();
				start = new double[] { p[0], 0, p[1], p[2] };
			}
			t.problem = new ReprojectionProblem(data, LensEstimator.template(family, data.width, data.height, t.degree),
				placement);
			t.parameters = t.problem.parameterCount();
			data.requireEnough(t.parameters, t.label(), placement.label());
			t.estimator = LensEstimator.estimator(data, t.problem, options, start, family, parallel);
			t.solution = t.estimator.serial().fit();
			t.fit = FitSummary.of(data, t.problem, t.estimator, t.solution, 0, options.seed);
		}
		catch (final OverlapLensException e) {
			t.refused = e.getMessage();
			t.refusedKind = e.kind();
			if (t.parameters == 0) t.parameters = family.identity(2, 2, t.degree).parameterCount() + (data.ids.size() - 1) *
				placement.count;
		}
	}

	/** Per fold: refit on the inliers outside the block, the held-out matches' residuals. */
	private double[][] crossValidate(final Trial t) {
		return folds.heldOutResiduals(t.problem, t.estimator, t.solution, t.label(), null, parallel);
	}

	/** Scores, refusals and the parsimonious choice among trials (see the class comment). */
	private ModelChoiceRecord.Stage decide(final List<Trial> ts) {
		final List<Trial> pool = new ArrayList<>();
		for (final Trial t : ts) if (t.refused == null) {
			if (t.held == null) try {
				t.held = crossValidate(t);
			}
			catch (final OverlapLensException e) {
				t.refused = e.getMessage();
				t.refusedKind = e.kind();
				continue;
			}
			pool.add(t);
		}
		if (pool.isEmpty()) {
			Trial first = ts.get(0);
			for (final Trial t : ts) if (t.refused != null) {
				first = t;
				break;
			}
			throw new OverlapLensException(first.refusedKind, "no model could be fitted and cross-validated: " + first
				.label() + ": " + first.refused);
		}
		double sigma = Double.POSITIVE_INFINITY;
		for (final Trial t : pool) sigma = Math.min(sigma, t.fit.residualSigma);
		final double cap = options.rejectSigma * sigma;
		for (final Trial t : pool) score(t, cap);
		Trial best = null;
		for (final Trial t : pool) if (best == null || t.tileScore < best.tileScore) best = t;
		// one standard error of the best score: the spread of its per-fold scores over the folds
		final double se = foldError(best);
		final String[] uncertain = new String[ts.size()];
		Trial pick = null, pinned = null;
		for (final Trial t : pool) {
			t.withinNoise = t.tileScore - best.tileScore <= se;
			uncertain[ts.indexOf(t)] = uncertainty(t);
			if (!t.withinNoise) continue;
			if (pinned == null || u(t) < u(pinned)) pinned = t;
			if (uncertain[ts.indexOf(t)] != null) continue;
			if (pick == null || t.parameters < pick.parameters || t.parameters == pick.parameters && t.tileScore < pick
				.tileScore)
				pick = t;
		}
		final boolean fallback = pick == null;
		if (fallback) pick = pinned;
		// the candidates that fit the overlaps about equally (CV within one standard error of the best CV): how far
		// apart their corrections are over the tile is what the overlaps cannot decide (Verdict's uncertainty floor)
		Trial bestCv = null;
		for (final Trial t : pool) if (bestCv == null || t.score < bestCv.score) bestCv = t;
		final double seCv = foldError(bestCv);
		final List<ModelChoiceRecord.Entry> entries = new ArrayList<>();
		for (int i = 0; i < ts.size(); i++) {
			final Trial t = ts.get(i);
			final boolean fitted = t.fit != null, scored = pool.contains(t);
			final ModelChoiceRecord.Entry e = new ModelChoiceRecord.Entry(t.family.toString(), t.family == LensFamily.POLYNOMIAL ? t.degree : 0,
				t.placement.label(), t.parameters, scored ? Math.sqrt(t.score) : Double.NaN, fitted ? u(t) : Double.NaN, fitted ? CorrectionUncertainty.affineFreeSize(t.fit.model)[0] :
						Double.NaN, scored ? Math.sqrt(t.tileScore) : Double.NaN, scored && t.withinNoise, t.refused != null ? t.refused : t == pick ? null : uncertain[i]);
			if (fitted) e.compare(t.fit.residualSigma, t.fit.model, pick.fit.model, scored && t.score - bestCv.score <= seCv);
			entries.add(e);
		}
		return new ModelChoiceRecord.Stage(entries, ts.indexOf(pick), cap, reason(pick, best, se, fallback, ts.get(0)
			.placement != ts.get(ts.size() - 1).placement));
	}

	/** A candidate's rms uncertainty over the tile, as its fit on all matches will have it. */
	private double u(final Trial t) {
		return uncertaintyScale * t.fit.correctionUncertainty.rms;
	}

	/** The capped held-out mean squared residual per fold, their mean, and the tile score. */
	private void score(final Trial t, final double cap) {
		t.foldScores = SpatialFolds.cappedMeanSquares(t.held, cap);
		t.score = SpatialFolds.mean(t.foldScores);
		final double u = u(t);
		t.tileScore = t.score + TILE_VARIANCE_WEIGHT * u * u;
	}

	/** Standard error of a trial's score, the mean of its per-fold scores: their standard deviation / sqrt(k). */
	private static double foldError(final Trial t) {
		return SpatialFolds.standardError(t.foldScores);
	}

	/** Null when the correction is well above its uncertainty over the whole tile, else why not. */
	private String uncertainty(final Trial t) {
		final double u = u(t), size = CorrectionUncertainty.affineFreeSize(t.fit.model)[0];
		if (u > UNCERTAINTY_LIMIT_PX) return String.format(Locale.ROOT, "its uncertainty over the tile, %.3f px rms, " +
			"is above %.1f px", u, UNCERTAINTY_LIMIT_PX);
		if (u > UNCERTAINTY_FRACTION * size) return String.format(Locale.ROOT, "its uncertainty over the tile, %.3f " +
			"px rms, is more than a third of its correction, %.3f px rms", u, size);
		return null;
	}

	private String reason(final Trial pick, final Trial best, final double se, final boolean fallback,
		final boolean placements)
	{
		final String what = placements ? pick.label() + " with " + pick.placement + " tiles" : pick.label();
		final String bestWhat = placements ? best.label() + " with " + best.placement + " tiles" : best.label();
		final String cv = String.format(Locale.ROOT, "tile score %.3f px (spatial-CV rms %.3f px, uncertainty over the " +
			"tile %.3f px rms; best: %s, %.3f px; %d blocks of %d x %d; one standard error of the best's mean squared " +
			"residual %.3g px^2)", Math.sqrt(pick.tileScore), Math.sqrt(pick.score), u(pick),
			bestWhat, Math.sqrt(best.tileScore), folds.folds(), BLOCKS, BLOCKS, se);
		if (fallback) return String.format(Locale.ROOT, "every candidate within one standard error of the best is " +
			"uncertain over the tile (rms above %.1f px or above a third of its correction): %s is the best pinned of " +
			"them (uncertainty %.3f px rms); %s", UNCERTAINTY_LIMIT_PX, what, u(pick), cv);
		if (pick == best) return what + " has the lowest " + cv + ", and nothing simpler is within one standard error";
		return String.format(Locale.ROOT, "%s has the fewest parameters (%d) of the candidates within one standard " +
			"error of the best whose correction is well above its uncertainty over the tile: %s", what, pick.parameters,
			cv);
	}

	/** result.json's older {@code candidates} list: the model stage, its CV rms as the held-out rms. */
	private List<LensFit.Candidate> candidates(final ModelChoiceRecord.Stage stage) {
		final List<LensFit.Candidate> c = new ArrayList<>();
		for (int i = 0; i < stage.candidates.size(); i++) {
			final ModelChoiceRecord.Entry e = stage.candidates.get(i);
			final Trial t = tried.get((e.degree > 0 ? e.model + " d=" + e.degree : e.model) + "/" + e.tileModel);
			// the model's own parameters, as this list always counted them (model_choice counts the placements too)
			c.add(new LensFit.Candidate(e.model, e.degree, t.family.parameterCount(t.degree), e.cvRmsPx, t.fit == null ? Double.NaN :
				t.fit.after.rms, t.fit == null ? 0 : t.fit.inliers, t.refused, i == stage.chosen));
		}
		return c;
	}
}
