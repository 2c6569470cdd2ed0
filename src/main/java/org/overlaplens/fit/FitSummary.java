package org.overlaplens.fit;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.overlaplens.OverlapLensException;
import org.overlaplens.model.LensModel;
import org.overlaplens.model.RadialDivisionModel;

/**
 * Turns an estimator's {@link Solution} into a {@link LensFit}, the same way for every {@link Estimator}:
 * refuses a folded or diverged model, residuals before and after on the inliers, the covariance
 * sigma^2 (J^T J)^-1 of the raw-pixel residuals with the standard errors and correlations derived from it
 * and the correction's uncertainty over the whole tile ({@link CorrectionUncertainty}),
 * the warnings about what the data cannot pin, and the k-fold held-out residual.
 */
final class FitSummary {

	private FitSummary() {}

	/**
	 * The refusal of a folded model, naming what was fitted (the smooth field is written as a polynomial, so its
	 * model says "polynomial") and, for the polynomial families, why: their high terms are pinned only where
	 * matches lie (the overlap strips), so with strips on few sides of the tile the interior runs free.
	 */
	static String foldMessage(final IndexedMatches d, final ReprojectionProblem pr, final LensModel model,
		final String fold)
	{
		final String family = model.type();
		final String what = pr.bending != null ? SmoothField.NAME + " field" : family + " model";
		final String detail = fold.startsWith(family + " model ") ? fold.substring(family.length() + 7) : fold;
		if (!(model instanceof org.overlaplens.model.PolynomialModel)) return "refusing the fitted " + what + ": " + detail;
		// which of the tile's four sides have an overlap strip: a point near the side's middle (within 25% of the
		// edge, in the middle half along it), where only that side's strip reaches
		final boolean[] side = new boolean[4];
		for (int i = 0; i < d.xa.length; i++) for (int e = 0; e < 2; e++) {
			final double u = (e == 0 ? d.xa[i] : d.xb[i]) / d.width, v = (e == 0 ? d.ya[i] : d.yb[i]) / d.height;
			final boolean midU = u >= 0.25 && u <= 0.75, midV = v >= 0.25 && v <= 0.75;
			side[0] |= u < 0.25 && midV;
			side[1] |= u > 0.75 && midV;
			side[2] |= v < 0.25 && midU;
			side[3] |= v > 0.75 && midU;
		}
		int sides = 0;
		for (final boolean b : side) if (b) sides++;
		return "refusing the fitted " + what + ": it " + detail + "; its high-order terms are pinned only in the " +
			"overlap strips, here on " + sides + " of the tile's 4 sides, and run free in the interior: use a radial " +
			"model (--model division or auto), or a montage whose overlaps reach all 4 sides of the tile (2x2 or larger)";
	}

	/**
	 * @param folds k of the held-out residual; below 2 there is none
	 * @param seed the folds' shuffle
	 */
	static LensFit of(final IndexedMatches d, final ReprojectionProblem pr, final Estimator estimator,
		final Solution s, final int folds, final long seed)
	{
		final double[] theta = s.theta;
		final boolean[] inlier = s.inlier;
		for (final double v : theta) if (!Double.isFinite(v))
			throw new OverlapLensException("the " + pr.template.type() + " fit diverged (non-finite parameters)");
		final int nm = pr.modelCount();
		final LensModel model = pr.model(theta);
		final String fold = model.foldProblem();
		if (fold != null) throw new OverlapLensException(foldMessage(d, pr, model, fold));
		final double[] weight = new double[pr.n];
		for (int i = 0; i < pr.n; i++) weight[i] = inlier[i] ? 1 : 0;
		final double[] r = new double[4 * pr.n], rho = new double[pr.n];
		pr.evaluate(theta, weight, r, null, rho);
		int nIn = 0;
		double ss = 0;
		for (int i = 0; i < pr.n; i++) if (inlier[i]) nIn++;
		for (final double v : r) ss += v * v;
		final double[] before = new double[nIn], after = new double[nIn];
		for (int i = 0, k = 0; i < pr.n; i++) if (inlier[i]) {
			before[k] = s.rhoBefore[i];
			after[k++] = rho[i];
		}
		// Covariance: sigma^2 (J^T J)^-1, sigma^2 from 2 scalar residuals per inlier match; J^T J summed match by
		// match (the Jacobian, 4 rows per match, is never held)
		final Covariance cov = covariance(pr, weight, theta, s.placementsEstimated);
		final int dof = Math.max(1, 2 * nIn - (s.placementsEstimated ? theta.length : nm));
		// floored: duplicated or noise-free data must not make the errors vanish (see NOISE_FLOOR)
		final double floor = ReprojectionEstimator.NOISE_FLOOR;
		final double s2 = Math.max(ss / dof, floor * floor);
		final double[] scale = model.reportScale();
		final double[] se = new double[nm];
		for (int j = 0; j < nm; j++) se[j] = Math.sqrt(Math.max(0, cov.inverse[j][j] * s2)) * Math.abs(scale[j]);
		final double[][] corr = new double[nm][nm];
		for (int a = 0; a < nm; a++) for (int b = 0; b < nm; b++) {
			final double den = Math.sqrt(cov.inverse[a][a] * cov.inverse[b][b]);
			corr[a][b] = den > 0 ? cov.inverse[a][b] / den : (a == b ? 1 : 0);
		}
		final LensFit.TileEstimate tiles = tiles(d, pr, theta, cov, s2, s.placementsEstimated);
		final List<String> warnings = new ArrayList<>(d.notes);
		centreWarning(model, se, corr, warnings);
		if (cov.condition > 1e8) warnings.add(String.format("the problem is badly conditioned (condition number " +
			"%.3g): some parameters are barely constrained by these overlaps", cov.condition));
		warnings.addAll(s.warnings);
		final ResidualStats held = folds >= 2 ? KFold.heldout(estimator, pr, s, folds, seed) : null;
		final LensFit.Residuals res = new LensFit.Residuals(Math.sqrt(s2), new ResidualStats(before),
			new ResidualStats(after), held, pr.n, nIn);
		final List<LensFit.Candidate> c = new ArrayList<>();
		c.add(new LensFit.Candidate(model.type(), nm, held == null ? Double.NaN : held.rms, res.after.rms, nIn, null));
		final LensFit fit = new LensFit(new LensFit.ModelEstimate(model, model.reportValues(), se, corr, cov.condition,
			CorrectionUncertainty.of(model, cov.inverse, s2, pr.bending == null ? null : pr.bending.bias)), tiles, res,
			estimator.objective(), s.meanDistance, warnings, c);
		// a penalised problem's covariance above is (J^T J + lambda B)^-1 sigma^2, its uncertainty adds the bias
		fit.bending = pr.bending;
		return fit;
	}

	/** Placements, offsets (montage position of the tile's pixel (0, 0)) and their standard errors. */
	private static LensFit.TileEstimate tiles(final IndexedMatches d, final ReprojectionProblem pr,
		final double[] theta, final Covariance cov, final double s2, final boolean placementsEstimated)
	{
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
				Math.sqrt(Math.max(0, cov.variance(b) * s2)), Math.sqrt(Math.max(0, cov.variance(b + 1) * s2)) });
		}
		return new LensFit.TileEstimate(pr.placement, d.ids, d.ids.get(pr.fixed), placements, offsets, offsetSe);
	}

	/**
	 * (J^T J)^-1 at theta over the matches of weight 1 (over the model's parameters alone when the placements were
	 * not estimated). Many tiles: from the sparse layout, without the dense p x p inverse (its model block is the
	 * inverse of the Schur complement, exactly; the condition number an estimate, {@link ConditionEstimate}); the
	 * dense pseudo-inverse when that is not positive definite.
	 */
	static Covariance covariance(final ReprojectionProblem pr, final double[] weight, final double[] theta,
		final boolean placementsEstimated)
	{
		final NormalEquations eq = new NormalEquations(pr, weight, null);
		final int p = theta.length, nm = pr.modelCount();
		if (pr.sparse()) {
			final TileGraphNormal n = (TileGraphNormal) eq.matrix();
			eq.at(theta, n, new double[p]);
			if (!placementsEstimated) return new Covariance(n.modelBlock());
			final Covariance c = n.covariance();
			if (c != null) return c;
		}
		final double[][] jtj = new double[p][p];
		eq.at(theta, jtj, new double[p]);
		return new Covariance(placementsEstimated ? jtj : modelBlock(jtj, nm));
	}

	/** The model parameters' block of J^T J: the normal matrix of the model columns alone. */
	static double[][] modelBlock(final double[][] jtj, final int nm) {
		final double[][] out = new double[nm][];
		for (int i = 0; i < nm; i++) out[i] = Arrays.copyOf(jtj[i], nm);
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
			// the cause, not a guess at the geometry: with K indistinguishable from 0 there is no centre to find
			final double k = model.reportValues()[0];
			warnings.add(!(Math.abs(k) >= 3 * se[0]) ? String.format(java.util.Locale.ROOT, "the data cannot pin the " +
				"optical centre (standard error %.1f, %.1f px): K = %.3g +- %.2g px^-2 is not significantly different " +
				"from 0, and a distortion of no measurable size has no centre to locate", sx, sy, k, se[0]) : String
					.format(java.util.Locale.ROOT, "the data cannot pin the optical centre (standard error %.1f, %.1f px; " +
						"correlation with K %.3f): the overlaps constrain it too little; wider overlaps in both directions " +
						"pin it", sx, sy, maxCorr));
		}
	}
}
