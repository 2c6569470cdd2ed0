package org.overlaplens.fit;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;

import org.overlaplens.OverlapLensException;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.LensFamily;
import org.overlaplens.model.LensModel;
import org.overlaplens.model.RadialDivisionModel;

/**
 * Estimates a lens correction and the tile placements from pairwise matches. Default: the raw-pixel
 * reprojection objective ({@link ReprojectionProblem}) with all placements but the fixed tile's
 * estimated jointly with the model by Levenberg-Marquardt ({@link LevenbergMarquardt}, analytic Jacobian), Huber weights and
 * MAD-based outlier rejection, then a plain least-squares pass on the inliers for the covariance.
 * The report's objective ("paper") is available with the offsets held fixed ({@link PaperFit}).
 */
public final class LensEstimator {

	private LensEstimator() {}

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
		final MatchData data;
		try {
			data = MatchData.of(distinct, tileSizes, initialOffsets, fixedTile, alsoFixed);
		}
		catch (final OverlapLensException e) {
			if (distinct.size() == matches.size()) throw e;
			throw new OverlapLensException(e.getMessage() + " (" + (matches.size() - distinct.size()) + " of the " +
				matches.size() + " matches are exact repeats, counted once)");
		}
		data.repeats = matches.size() - distinct.size();
		data.notes.addAll(notes);
		if (options.model == ModelChoice.AUTO) return auto(data, options);
		return fitFamily(data, options, options.model.family(), true, null);
	}

	static LensFit auto(final MatchData data, final FitOptions options) {
		if (options.objective != Objective.REPROJECTION)
			throw new OverlapLensException("--model auto needs the reprojection objective");
		final FitOptions o = options.copy();
		if (o.folds < 2) o.folds = new FitOptions().folds;
		final List<LensFit.Candidate> cands = new ArrayList<>();
		final List<LensFit> fits = new ArrayList<>();
		LensFit division = null;
		for (final LensFamily family : LensFamily.values()) {
			try {
				// division2 nests division: start it from division's optimum (K2 = 0), which saves
				// the slow crawl along its nearly degenerate K1-K2 valley
				double[] start = null;
				if (family == LensFamily.DIVISION2 && division != null) {
					final double[] d = division.model.parameters();
					start = new double[] { d[0], 0, d[1], d[2] };
				}
				final LensFit f = fitFamily(data, o, family, true, start);
				if (family == LensFamily.DIVISION) division = f;
				fits.add(f);
				cands.add(new LensFit.Candidate(family.toString(), f.model.parameterCount(), f.heldout.rms, f.after.rms, f.inliers,
					null));
			}
			catch (final OverlapLensException e) {
				fits.add(null);
				cands.add(new LensFit.Candidate(family.toString(), template(family, data, o).parameterCount(), Double.NaN,
					Double.NaN, 0, e.getMessage()));
			}
		}
		double best = Double.POSITIVE_INFINITY;
		for (final LensFit.Candidate c : cands) if (c.refused == null) best = Math.min(best, c.heldoutRms);
		int pick = -1;
		for (int i = 0; i < cands.size(); i++) {
			final LensFit.Candidate c = cands.get(i);
			if (c.refused != null || c.heldoutRms > best * (1 + o.autoTie)) continue;
			if (pick < 0 || c.parameters < cands.get(pick).parameters) pick = i;
		}
		if (pick < 0) throw new OverlapLensException("no model family could be fitted: " + cands.get(0).refused);
		return fits.get(pick).withCandidates(cands);
	}

	/** The identity model of a family. */
	public static LensModel template(final LensFamily family, final int width, final int height, final int degree) {
		return family.identity(width, height, degree);
	}

	static LensModel template(final LensFamily family, final MatchData d, final FitOptions o) {
		return template(family, d.width, d.height, o.degree);
	}

	/** One family; start = the model's initial normalised parameters (null: the identity). */
	static LensFit fitFamily(final MatchData d, final FitOptions o, final LensFamily family, final boolean validate,
		final double[] start)
	{
		final LensModel t = template(family, d, o);
		final ReprojectionProblem pr = d.problem(t, o.tileModel);
		try (ReprojectionProblem.Threads pool = pr.threads(o.threads)) {
			return fitFamily(d, o, family, validate, start, t, pr);
		}
	}

	private static LensFit fitFamily(final MatchData d, final FitOptions o, final LensFamily family,
		final boolean validate, final double[] start, final LensModel t, final ReprojectionProblem pr)
	{
		d.requireEnough(pr.parameterCount(), family.toString(), o.tileModel.label());
		if (o.objective == Objective.PAPER) return PaperEstimate.fit(d, pr, o);
		final double[] theta00 = pr.pack(t, d.initialPlacements(o.tileModel));
		final double[] rho = new double[pr.n];
		pr.evaluate(theta00, new double[4 * pr.n], null, rho);
		final double[] rhoBefore = rho.clone();
		final double[] theta0 = start == null ? theta00 : pr.pack(t.withParameters(start), d.initialPlacements(
			o.tileModel));
		if (start != null) pr.evaluate(theta0, new double[4 * pr.n], null, rho);
		// Robust rounds: Huber weights from the current residuals, then (from round 1) rejection.
		double[] theta = theta0;
		boolean[] inlier = new boolean[pr.n];
		Arrays.fill(inlier, true);
		for (int round = 0; round < o.maxRobustRounds; round++) {
			final double sigma = robustSigma(rho);
			final boolean[] next = new boolean[pr.n];
			for (int i = 0; i < pr.n; i++) {
				next[i] = round == 0 || rho[i] <= o.rejectSigma * sigma;
				final double hub = o.huberSigma * sigma;
				pr.weight[i] = next[i] ? (rho[i] > hub ? hub / rho[i] : 1) : 0;
			}
			// settled when (almost) no match changes sides: borderline points may flip forever
			int changed = 0;
			for (int i = 0; i < pr.n; i++) if (next[i] != inlier[i]) changed++;
			if (round > 1 && changed <= Math.max(1, pr.n / 1000)) break;
			inlier = next;
			theta = solve(pr, theta);
			pr.evaluate(theta, new double[4 * pr.n], null, rho);
		}
		final double sigma = robustSigma(rho);
		int nIn = 0;
		for (int i = 0; i < pr.n; i++) {
			inlier[i] = rho[i] <= o.rejectSigma * sigma;
			pr.weight[i] = inlier[i] ? 1 : 0;
			if (inlier[i]) nIn++;
		}
		d.requireInliers(nIn, pr.parameterCount(), family.toString());
		theta = solve(pr, theta);
		return finish(d, pr, o, theta, inlier, rhoBefore, Objective.REPROJECTION.toString(), Double.NaN, validate, true);
	}

	/** Builds the LensFit: refuses folded/diverged models, residual stats, covariance, k-fold. */
	static LensFit finish(final MatchData d, final ReprojectionProblem pr, final FitOptions o, final double[] theta,
		final boolean[] inlier, final double[] rhoBefore, final String objective, final double paperD,
		final boolean validate, final boolean placementsEstimated)
	{
		for (final double v : theta) if (!Double.isFinite(v))
			throw new OverlapLensException("the " + pr.template.type() + " fit diverged (non-finite parameters)");
		final int nm = pr.modelCount();
		final LensModel model = pr.template.withParameters(Arrays.copyOf(theta, nm));
		final String fold = model.foldProblem();
		if (fold != null && validate) throw new OverlapLensException("refusing the fitted model: " + fold);
		for (int i = 0; i < pr.n; i++) pr.weight[i] = inlier[i] ? 1 : 0;
		final double[] r = new double[4 * pr.n], rho = new double[pr.n];
		final double[][] jac = new double[4 * pr.n][theta.length];
		pr.evaluate(theta, r, jac, rho);
		int nIn = 0;
		double ss = 0;
		for (int i = 0; i < pr.n; i++) if (inlier[i]) nIn++;
		for (final double v : r) ss += v * v;
		final double[] before = new double[nIn], after = new double[nIn];
		for (int i = 0, k = 0; i < pr.n; i++) if (inlier[i]) {
			before[k] = rhoBefore[i];
			after[k++] = rho[i];
		}
		// Covariance: sigma^2 (J^T J)^-1, sigma^2 from 2 scalar residuals per inlier match.
		final double[][] jUse = placementsEstimated ? jac : modelColumns(jac, nm);
		final Covariance cov = new Covariance(jUse);
		final int dof = Math.max(1, 2 * nIn - jUse[0].length);
		// floored: duplicated or noise-free data must not make the errors vanish (see NOISE_FLOOR)
		final double s2 = Math.max(ss / dof, NOISE_FLOOR * NOISE_FLOOR);
		final double[] scale = model.reportScale();
		final double[] se = new double[nm];
		for (int j = 0; j < nm; j++) se[j] = Math.sqrt(Math.max(0, cov.inverse[j][j] * s2)) * Math.abs(scale[j]);
		final double[][] corr = new double[nm][nm];
		for (int a = 0; a < nm; a++) for (int b = 0; b < nm; b++) {
			final double den = Math.sqrt(cov.inverse[a][a] * cov.inverse[b][b]);
			corr[a][b] = den > 0 ? cov.inverse[a][b] / den : (a == b ? 1 : 0);
		}
		final double[][] q = pr.placements(theta);
		final Map<String, double[]> placements = new LinkedHashMap<>(), offsets = new LinkedHashMap<>(),
			offsetSe = new LinkedHashMap<>();
		final double[] g = new double[2];
		for (int t = 0; t < pr.tiles; t++) {
			final String id = d.ids.get(t);
			placements.put(id, q[t]);
			pr.placement.apply(q[t], 0, 0.5 * d.width, 0.5 * d.height, 0.5 * d.width, 0, 0, g);
			offsets.put(id, g.clone());
			final int b = pr.base(t);
			offsetSe.put(id, b < 0 || !placementsEstimated ? new double[2] : new double[] {
				Math.sqrt(Math.max(0, cov.inverse[b][b] * s2)), Math.sqrt(Math.max(0, cov.inverse[b + 1][b + 1] * s2)) });
		}
		final List<String> warnings = new ArrayList<>(d.notes);
		if (fold != null) warnings.add(fold);
		centreWarning(model, se, corr, warnings);
		if (cov.condition > 1e8) warnings.add(String.format("the problem is badly conditioned (condition number " +
			"%.3g): some parameters are barely constrained by these overlaps", cov.condition));
		final ResidualStats held = o.folds >= 2 ? KFold.heldout(d, pr, o, theta, inlier, objective) : null;
		final LensFit f = new LensFit(model, objective, pr.placement, d.ids, d.ids.get(pr.fixed), placements, offsets,
			offsetSe, model.reportValues(), se, corr, cov.condition, Math.sqrt(s2), new ResidualStats(before),
			new ResidualStats(after), held, pr.n, nIn, paperD, warnings, new ArrayList<>());
		final List<LensFit.Candidate> c = new ArrayList<>();
		c.add(new LensFit.Candidate(model.type(), nm, held == null ? Double.NaN : held.rms, f.after.rms, nIn, null));
		return f.withCandidates(c);
	}

	static double[][] modelColumns(final double[][] jac, final int nm) {
		final double[][] out = new double[jac.length][];
		for (int i = 0; i < jac.length; i++) out[i] = Arrays.copyOf(jac[i], nm);
		return out;
	}

	/** The centre is pinned when its standard error is below 2% of the tile and it is not tied to K. */
	static void centreWarning(final LensModel model, final double[] se, final double[][] corr,
		final List<String> warnings)
	{
		if (!(model instanceof RadialDivisionModel)) return;
		final int c = ((RadialDivisionModel) model).terms();
		final double sx = se[c], sy = se[c + 1];
		final double maxCorr = Math.max(Math.abs(corr[0][c]), Math.abs(corr[0][c + 1]));
		if (sx > 0.02 * model.width || sy > 0.02 * model.height || maxCorr > 0.99 || !Double.isFinite(sx) ||
			!Double.isFinite(sy))
		{
			warnings.add(String.format("the data cannot pin the optical centre (standard error %.1f, %.1f px; " +
				"correlation with K %.3f): acquire a 4-way overlap (2x2 tiles sharing a corner) or a wider overlap, " +
				"in both directions", sx, sy, maxCorr));
		}
	}

	static double robustSigma(final double[] rho) {
		return Math.max(NOISE_FLOOR, ResidualStats.median(rho) / RAYLEIGH_MEDIAN);
	}

	/** Levenberg-Marquardt from theta0 with the problem's current weights. */
	static double[] solve(final ReprojectionProblem pr, final double[] theta0) {
		return LevenbergMarquardt.minimize(pr, theta0);
	}

	/** A deterministic permutation for the folds. */
	static int[] shuffled(final int n, final long seed) {
		final int[] idx = new int[n];
		for (int i = 0; i < n; i++) idx[i] = i;
		final SplittableRandom rnd = new SplittableRandom(seed);
		for (int i = n - 1; i > 0; i--) {
			final int j = rnd.nextInt(i + 1);
			final int t = idx[i];
			idx[i] = idx[j];
			idx[j] = t;
		}
		return idx;
	}
}
