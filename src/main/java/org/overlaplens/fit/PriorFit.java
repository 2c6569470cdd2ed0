package org.overlaplens.fit;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.overlaplens.model.BendingEnergy;
import org.overlaplens.model.LensPrior;
import org.overlaplens.model.PolynomialModel;
import org.overlaplens.model.PriorDeviationModel;
import org.overlaplens.util.Parallel;

/**
 * {@code --prior FILE} (issue 30): the change of the lens from an earlier calibration. The correction is the
 * prior's polynomial plus a deviation of the same degree ({@link PriorDeviationModel}), fitted by the reprojection
 * objective with a penalty lambda d^T B d toward the prior, B the deviation's Dirichlet energy over the tile
 * ({@link BendingEnergy} of order 1: the mean squared gradient of the deviation field, zero only for a constant
 * one, which the tile placements absorb anyway). Its weight is chosen as {@link SmoothField}'s, by the spatial
 * cross-validation of {@link ModelSelection} over {@link #GRID}, taking the largest weight (the closest to the
 * prior) whose held-out score is within one standard error of the best. The largest weight of the grid is the
 * prior unchanged: where it is chosen (the overlaps measure no change), the deviation is set to zero and the
 * correction written is the prior itself. The tile placement is --tile-model (translation under auto).
 */
final class PriorFit {

	/** Relative weights ({@link SmoothField#unit}): 1e-6 (nearly a free polynomial) to 1e4 (the prior). */
	static final double[] GRID = { 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1, 10, 100, 1e3, 1e4 };
	static final int ORDER = 1;
	static final String NAME = "prior";

	private PriorFit() {}

	/** What the fit found against the prior (result.json's "prior"), read by {@link PriorVerdict}. */
	public static final class Record {
		public final String source, kind;
		public final double approximationRms, approximationMax;
		/** The prior's own size over the tile modulo affine {rms, max} (px). */
		public final double[] priorSize;
		/** The deviation's size over the tile modulo affine {rms, max} and its uncertainty {rms, max} (px). */
		public final double[] deviation, uncertainty;
		/** The chosen relative weight, and whether it is the prior unchanged (the grid's largest). */
		public final double weight;
		public final boolean unchanged;
		/** Held-out rms of the spatial CV: the prior alone, the chosen update, the free-est (smallest weight). */
		public final double heldoutPrior, heldoutChosen, heldoutFree;
		/** Residual sigma per coordinate of the free-est fit (smallest weight) (px). */
		public final double sigmaFree;
		final double[] weights, scores, errors;

		Record(final LensPrior.Mapped m, final double[] priorSize, final double[] deviation, final double[] uncertainty,
			final int pick, final double[] rms, final double[] se, final double sigmaFree)
		{
			source = m.prior.source;
			kind = m.prior.kind;
			approximationRms = m.approximationRms;
			approximationMax = m.approximationMax;
			this.priorSize = priorSize;
			this.deviation = deviation;
			this.uncertainty = uncertainty;
			weight = GRID[pick];
			unchanged = pick == GRID.length - 1;
			heldoutPrior = rms[GRID.length - 1];
			heldoutChosen = rms[pick];
			heldoutFree = rms[0];
			this.sigmaFree = sigmaFree;
			weights = GRID.clone();
			scores = rms;
			errors = se;
		}

		public Map<String, Object> toJson() {
			final Map<String, Object> m = new LinkedHashMap<>();
			m.put("source", source);
			m.put("kind", kind);
			m.put("approximation_rms_px", approximationRms);
			m.put("approximation_max_px", approximationMax);
			m.put("prior_rms_px", priorSize[0]);
			m.put("prior_max_px", priorSize[1]);
			m.put("deviation_rms_px", deviation[0]);
			m.put("deviation_max_px", deviation[1]);
			m.put("deviation_uncertainty_rms_px", uncertainty[0]);
			m.put("deviation_uncertainty_max_px", uncertainty[1]);
			m.put("unchanged", unchanged);
			m.put("weight", weight);
			m.put("heldout_rms_prior_px", heldoutPrior);
			m.put("heldout_rms_updated_px", heldoutChosen);
			m.put("heldout_rms_free_px", heldoutFree);
			m.put("sigma_free_px", sigmaFree);
			m.put("weights", org.overlaplens.util.Json.list(weights));
			m.put("weight_heldout_rms_px", org.overlaplens.util.Json.list(scores));
			m.put("definition", "correction = the prior's polynomial (affine removed) + a deviation of its degree, " +
				"penalised toward zero by its Dirichlet energy; weight by spatial cross-validation; sizes over the " +
				"whole tile modulo an affine");
			return m;
		}
	}

	static LensFit fit(final IndexedMatches data, final FitOptions o, final Parallel parallel) {
		final LensPrior.Mapped mapped = o.prior.onTile(data.width, data.height);
		final PolynomialModel p0 = mapped.polynomial;
		final ReprojectionProblem base = new ReprojectionProblem(data, PriorDeviationModel.at(p0), o.tileModel);
		final double[][] b = BendingEnergy.matrix(p0, ORDER);
		final double unit = SmoothField.unit(data, base, b, parallel);
		final SpatialFolds folds = SpatialFolds.of(data, ModelSelection.BLOCKS);
		if (folds.folds() < 2) throw new org.overlaplens.OverlapLensException("the matches fall in fewer than 2 of " +
			"the " + ModelSelection.BLOCKS + " x " + ModelSelection.BLOCKS + " blocks of the tile: the deviation from " +
			"--prior cannot be cross-validated");
		// the inliers: a robust fit at the smallest weight (nearly free, as SmoothField fixes its inliers), then a
		// least-squares refit on them at every weight, each started from its neighbour's
		final int k = GRID.length;
		final ReprojectionProblem[] prs = new ReprojectionProblem[k];
		prs[0] = base.penalised(SmoothField.scaled(b, GRID[0] * unit), null);
		final Solution robust = new ReprojectionEstimator(data, prs[0], o, null, NAME, parallel).fit();
		final double cap = o.rejectSigma * SmoothField.sigma(prs[0], robust);
		final double[] score = new double[k], se = new double[k], rms = new double[k];
		final Solution[] sol = new Solution[k];
		Solution previous = robust;
		final double[][] starts = new double[folds.folds()][];
		for (int g = 0; g < k; g++) {
			if (g > 0) prs[g] = base.penalised(SmoothField.scaled(b, GRID[g] * unit), null);
			final Estimator e = new ReprojectionEstimator(data, prs[g], o, null, NAME, parallel);
			sol[g] = new Solution(e.refit(robust.inlier, previous), robust.inlier, robust.rhoBefore, true, Double.NaN,
				robust.warnings);
			final double[][] held = folds.heldOutResiduals(prs[g], e, sol[g], String.format(Locale.ROOT,
				"%s (weight %.0e)", NAME, GRID[g]), starts);
			final double[] s = SmoothField.score(held, cap);
			score[g] = s[0];
			se[g] = s[1];
			rms[g] = Math.sqrt(s[0]);
			previous = sol[g];
		}
		int best = 0;
		for (int g = 1; g < k; g++) if (score[g] < score[best]) best = g;
		int pick = best;
		for (int g = best + 1; g < k; g++) if (score[g] - score[best] <= se[best]) pick = g;
		Solution chosen = sol[pick];
		if (pick == k - 1) {
			// the overlaps measure no change: the prior exactly, the placements as fitted against it
			final double[] theta = chosen.theta.clone();
			Arrays.fill(theta, 0, base.modelCount(), 0);
			chosen = new Solution(theta, chosen.inlier, chosen.rhoBefore, true, Double.NaN, chosen.warnings);
		}
		final ReprojectionProblem pr = prs[pick];
		final Estimator e = new ReprojectionEstimator(data, pr, o, null, NAME, parallel);
		final LensFit fit = FitSummary.of(data, pr, e, chosen, o.folds, o.seed);
		fit.matchResiduals = MatchResiduals.at(pr, chosen);
		final PriorDeviationModel m = (PriorDeviationModel) fit.model;
		final double sigmaFree = SmoothField.sigma(prs[0], sol[0]);
		fit.prior = new Record(mapped, CorrectionUncertainty.affineFreeSize(p0), CorrectionUncertainty.affineFreeSize(m
			.deviation()), new double[] { fit.correctionUncertainty.rms, fit.correctionUncertainty.max }, pick, rms, se,
			sigmaFree);
		return fit;
	}
}
