package org.overlaplens.fit;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * Whether to apply a fit's correction (issue 15 item 4): the overlap residuals cannot say it (the tile's
 * interior is never observed), so this compares the correction's size over the whole tile with its own
 * uncertainty there, both modulo an affine on the same 41 x 41 grid ({@link CorrectionUncertainty}).
 * The uncertainty includes the model choice (issue 25): under {@code --model auto} the other candidates that fit
 * the overlaps about equally (spatial CV within one standard error of the best) may still disagree over the tile's
 * interior, which no match observes; the largest such difference from the chosen correction (modulo affine,
 * {@link ModelChoiceRecord.Stage#widestEqual}) is a floor for the uncertainty used below.
 * The rules, in order (docs/cli.md, result.json's {@code verdict}):
 * <ol>
 * <li>insufficient_data: fewer than {@link #MIN_INLIERS} inliers, or 5 per model parameter; or a condition
 * number above {@link #CONDITION_LIMIT} (directions the pseudo-inverse drops are missing from the
 * uncertainty, so it cannot be trusted).</li>
 * <li>misfit: the family is biased by the result's own evidence. When other candidates were fitted (auto), one
 * of them fits at least {@link #MISFIT_RATIO} x closer (residual sigma) and at the noise floor (at most
 * {@link #MISFIT_FACTOR} x the SIFT noise, {@link #SIFT_NOISE_PX}); for a named model, its residual sigma per
 * coordinate is above {@link #MISFIT_FACTOR} x the SIFT noise. The
 * uncertainty, a variance, does not see bias: such a correction is never applied; the next step names the model
 * that fits.</li>
 * <li>insufficient_data: 3 x the uncertainty max at least max(correction max / 2, {@link #UNCERTAINTY_LIMIT_PX}):
 * the data cannot tell a correction of this size from a wrong one.</li>
 * <li>no_distortion: the correction max is below {@link #SIZE_FLOOR_PX} or below 3 x its uncertainty max
 * (not significant, and by 3. any distortion is bounded well below a pixel).</li>
 * <li>apply otherwise.</li>
 * </ol>
 * A residual sigma above the misfit level without a closer candidate (every family fits as badly: matching, not the
 * lens, may be the problem) and a low inlier fraction are reasons without changing the decision.
 */
public final class Verdict {

	public enum Decision {
		APPLY("apply"), NO_DISTORTION("no_distortion"), INSUFFICIENT_DATA("insufficient_data"), MISFIT("misfit");

		public final String label;

		Decision(final String label) {
			this.label = label;
		}
	}

	/** Below this largest displacement over the tile (px) a correction changes no feature a user sees. */
	static final double SIZE_FLOOR_PX = 0.1;
	/** 3 x the uncertainty max must stay below this (px) for either a correction or its absence to be claimed. */
	static final double UNCERTAINTY_LIMIT_PX = 0.2;
	/** Fewest inliers for any decision but insufficient_data. */
	static final int MIN_INLIERS = 30;
	/** The condition number above which FitSummary warns that some parameters are barely constrained. */
	static final double CONDITION_LIMIT = 1e8;
	/** SIFT keypoint localisation noise per coordinate on well-focused TEM tiles (px). */
	static final double SIFT_NOISE_PX = 0.3;
	/** A residual sigma this many times the SIFT noise is misfit, not noise. */
	static final double MISFIT_FACTOR = 2;
	/** Under auto, misfit needs a candidate whose residual sigma is this many times smaller. */
	static final double MISFIT_RATIO = 1.5;
	/** An inlier fraction below this is worth a reason (matching, not the lens, may be the problem). */
	static final double LOW_INLIER_FRACTION = 0.5;
	/** What pins a lens field in the benchmark of issue 15: 3 x 3 tiles, 20% overlap. */
	static final int PIN_TILES_PER_SIDE = 3;
	static final double PIN_OVERLAP = 0.2;

	public final Decision decision;
	public final List<String> reasons;
	public final String nextStep;
	/** Largest and rms displacement of the correction over the tile modulo affine (px). */
	public final double correctionMax, correctionRms;

	private Verdict(final Decision decision, final List<String> reasons, final String nextStep,
		final double correctionMax, final double correctionRms)
	{
		this.decision = decision;
		this.reasons = Collections.unmodifiableList(reasons);
		this.nextStep = nextStep;
		this.correctionMax = correctionMax;
		this.correctionRms = correctionRms;
	}

	public static Verdict of(final LensFit fit) {
		final double[] size = CorrectionUncertainty.affineFreeSize(fit.model);
		final double c = size[1];
		final ModelChoiceRecord.Stage stage = fit.modelChoice == null ? null : fit.modelChoice.last();
		// the model choice's share of the uncertainty: a candidate that fits the overlaps as well, corrected otherwise
		final ModelChoiceRecord.Entry other = stage == null ? null : stage.widestEqual();
		final boolean choiceDominates = other != null && other.differsMaxPx > fit.correctionUncertainty.max;
		final double u = choiceDominates ? other.differsMaxPx : fit.correctionUncertainty.max, u3 = 3 * u;
		final List<String> reasons = new ArrayList<>();
		final int minInliers = Math.max(MIN_INLIERS, 5 * fit.model.parameterCount());
		final boolean fewInliers = fit.inliers < minInliers;
		final boolean illConditioned = !(fit.conditionNumber <= CONDITION_LIMIT);
		final boolean uncertain = !(u3 < Math.max(c / 2, UNCERTAINTY_LIMIT_PX));
		final ModelChoiceRecord.Entry closest = stage == null ? null : stage.closest();
		final boolean high = fit.residualSigma > MISFIT_FACTOR * SIFT_NOISE_PX;
		// under auto the noise floor is the closest candidate's, when that one fits at the SIFT noise level
		final boolean closer = closest != null && closest.sigmaPx * MISFIT_RATIO < fit.residualSigma &&
			closest.sigmaPx <= MISFIT_FACTOR * SIFT_NOISE_PX;
		final boolean misfit = stage == null ? high : closer;
		final String uncertainty = f("its uncertainty %.3f px max", u) + (choiceDominates ? f(" (the model choice: %s " +
			"with %s tiles fits the overlaps as well and differs by %.3f px max, %.3f px rms; the fit's own %.3f px)", other
				.label(), other.tileModel, other.differsMaxPx, other.differsRmsPx, fit.correctionUncertainty.max) : "");
		final String sizes = f("correction %.3f px max over the tile modulo affine, %s x %s", c, ratio(c, u), uncertainty);
		if (fewInliers) reasons.add(f("too few inliers: %d, this model needs %d or more", fit.inliers, minInliers));
		if (illConditioned) reasons.add(f("condition number %.3g above %.0e: some parameters are barely " +
			"constrained and missing from the uncertainty", fit.conditionNumber, CONDITION_LIMIT));
		final Decision d;
		if (fewInliers || illConditioned) d = Decision.INSUFFICIENT_DATA;
		else if ((c < SIZE_FLOOR_PX || c < u3) && paperDegenerate(fit)) {
			d = Decision.INSUFFICIENT_DATA;
			reasons.add(sizes + ": the paper objective is degenerate here, not the lens absent: holding the offsets at " +
				"the project's (eq. 3), " + (fit.after.rms >= fit.before.rms ? f("its fit did not reduce the raw-pixel " +
					"residual (rms %.3f -> %.3f px)", fit.before.rms, fit.after.rms) : f("it leaves residual sigma %.3f px " +
						"per coordinate, above %.0f x the SIFT noise", fit.residualSigma, MISFIT_FACTOR)) + ", so the offsets' " +
				"errors, not the lens, decide it");
		}
		else if (misfit) {
			d = Decision.MISFIT;
			reasons.add(closer ? f("residual sigma %.3f px per coordinate, while %s with %s tiles fits to %.3f px (%.1f x " +
				"closer): the %s correction is biased and would make the tile worse where no match sees it", fit
					.residualSigma, closest.label(), closest.tileModel, closest.sigmaPx, fit.residualSigma / closest.sigmaPx,
				fit.model.type()) : f("residual sigma %.3f px per coordinate, above %.0f x the SIFT noise (%.1f px): the %s " +
					"family is biased on these data", fit.residualSigma, MISFIT_FACTOR, SIFT_NOISE_PX, fit.model.type()));
			reasons.add(sizes);
		}
		else if (uncertain) {
			d = Decision.INSUFFICIENT_DATA;
			reasons.add(sizes + f(": the uncertainty is too large to tell (3 x it must stay below max(%.1f px, half the " +
				"correction))", UNCERTAINTY_LIMIT_PX));
		}
		else if (c < SIZE_FLOOR_PX || c < u3) {
			d = Decision.NO_DISTORTION;
			reasons.add(sizes + (c < SIZE_FLOOR_PX ? f(": below %.1f px", SIZE_FLOOR_PX) : ": not significant (below 3 x)"));
		}
		else {
			d = Decision.APPLY;
			reasons.add(sizes + ": significant (3 x or more)");
		}
		if (high && !misfit) reasons.add(f("residual sigma %.3f px per coordinate is above %.0f x the SIFT noise (%.1f " +
			"px)", fit.residualSigma, MISFIT_FACTOR, SIFT_NOISE_PX) + (stage == null ? "" : ", and no candidate fits " +
				"much closer: the matches (or the tile placement), not the lens model, may be the problem"));
		final double fraction = fit.total == 0 ? 0 : (double) fit.inliers / fit.total;
		if (fraction < LOW_INLIER_FRACTION) reasons.add(f("only %.0f%% of the matches are inliers (%d of %d)",
			100 * fraction, fit.inliers, fit.total));
		return new Verdict(d, reasons, nextStep(d, fit, fewInliers, c, u3, stage, closest), c, size[0]);
	}

	/** correction / uncertainty, as "12" or "0.8" (the ratio the rules compare with 3). */
	private static String ratio(final double c, final double u) {
		if (!(u > 0)) return "infinitely many";
		final double r = c / u;
		return r >= 10 ? f("%.0f", r) : f("%.1f", r);
	}

	/** The command line's words for a candidate (so the user can run exactly it). */
	static String options(final ModelChoiceRecord.Entry e) {
		return "--model " + e.model + (e.degree > 0 ? " --degree " + e.degree : "") + " --tile-model " + e.tileModel;
	}

	private static String nextStep(final Decision d, final LensFit fit, final boolean fewInliers, final double c,
		final double u3, final ModelChoiceRecord.Stage stage, final ModelChoiceRecord.Entry closest)
	{
		if (d == Decision.APPLY) return "use the correction: open corrected.xml in TrakEM2 (estimate writes it beside " +
			"this result.json); to put it into another project of this camera: java -jar target/overlap-lens.jar apply " +
			"PROJECT.xml --model result.json --out CORRECTED.xml, or in Fiji: Plugins > Transform > Overlap Lens > " +
			"Apply Lens Correction to TrakEM2 Project...";
		if (d == Decision.INSUFFICIENT_DATA && paperDegenerate(fit) && !fewInliers) return "fit with --objective " +
			"reprojection (the default), which estimates the offsets with the lens";
		// the measured size, not a bound on the true one: that is the size plus a few standard errors
		if (d == Decision.NO_DISTORTION) return f("no correction needed: the measured distortion is %.3f px at most " +
			"over the tile modulo affine, below 3 x its uncertainty (%.3f px); leave the project as it is", c, u3 / 3);
		final Geometry g = Geometry.of(fit);
		final boolean geometryPins = g.cols >= PIN_TILES_PER_SIDE && g.rows >= PIN_TILES_PER_SIDE &&
			g.overlapX >= PIN_OVERLAP - 0.005 && g.overlapY >= PIN_OVERLAP - 0.005; // "20%" as printed
		final String had = "these data: " + g;
		final String acquire = f("acquire a %dx%d montage (or larger) with >= %.0f%% overlap in x and y", PIN_TILES_PER_SIDE,
			PIN_TILES_PER_SIDE, 100 * PIN_OVERLAP);
		if (d == Decision.MISFIT) {
			if (stage == null) return "do not use this correction; run estimate again with its defaults (--model auto " +
				"--tile-model auto), which fit the other lens families and tile placements and choose the one that fits";
			final String fits = closest.label() + " with " + closest.tileModel + " tiles";
			if (closest.refused == null) return "do not use this correction; the model that fits is " + fits + ": run " +
				"estimate (or fit on matches.csv) with " + options(closest) + " and check its verdict";
			return "do not use this correction; the model that fits, " + fits + ", is not pinned over the tile by " + had +
				" (" + closest.refused + "): " + (geometryPins ? "more matches per overlap (more texture or contrast)" :
					acquire) + ", then run estimate again";
		}
		// a family with fewer parameters than the model's pins more from the same overlaps
		final String simpler = fit.model.parameterCount() > 3 ? "fit a simpler model (--model division, or a lower " +
			"--degree)" : null;
		if (geometryPins) return (fewInliers || simpler == null ? "more matches per overlap (more texture or contrast)" :
			simpler + " or more matches per overlap") + "; " + had;
		return acquire + (fewInliers ? " and more matches" : "") + (simpler == null ? "" : ", or " + simpler) + "; " + had +
			f("; java -jar target/overlap-lens.jar plan --tile-size %d,%d predicts the uncertainty of other acquisitions",
				fit.model.width, fit.model.height);
	}

	/**
	 * The method's objective (eq. 3, offsets held fixed) whose fit did not reduce the raw-pixel residual, or left
	 * it well above the SIFT noise: the offsets' errors decide it (the hunt: K = -1.3e-11 for a true 2.88e-9,
	 * rms 1.82 -> 1.91 px; synth's default 2x2 with offsets 4 px off: K = -1.8e-12, rms 0.649 -> 0.661 px, where
	 * the default objective finds 1.27 px), so a small correction is no evidence that the lens is undistorted.
	 */
	private static boolean paperDegenerate(final LensFit fit) {
		return Objective.PAPER.toString().equals(fit.objective) && (fit.after.rms >= fit.before.rms ||
			fit.residualSigma > MISFIT_FACTOR * SIFT_NOISE_PX);
	}

	/** result.json's {@code verdict}. */
	public Map<String, Object> toJson() {
		final Map<String, Object> m = new LinkedHashMap<>();
		m.put("decision", decision.label);
		m.put("reasons", new ArrayList<Object>(reasons));
		m.put("next_step", nextStep);
		m.put("correction_max_px", correctionMax);
		m.put("correction_rms_px", correctionRms);
		return m;
	}

	/** One or two lines for the console, the decision first. */
	public String summary() {
		return "verdict: " + decision.label + " (" + String.join("; ", reasons) + ")" + "\n  next step: " + nextStep;
	}

	private static String f(final String format, final Object... args) {
		return String.format(Locale.ROOT, format, args);
	}

	/** The montage's layout from the fitted offsets: tile columns and rows, overlap fraction along each. */
	static final class Geometry {
		final int cols, rows;
		final double overlapX, overlapY;

		private Geometry(final int cols, final int rows, final double overlapX, final double overlapY) {
			this.cols = cols;
			this.rows = rows;
			this.overlapX = overlapX;
			this.overlapY = overlapY;
		}

		static Geometry of(final LensFit fit) {
			final int n = fit.tiles.size();
			final double[] x = new double[n], y = new double[n];
			for (int i = 0; i < n; i++) {
				final double[] o = fit.offsets.get(fit.tiles.get(i));
				x[i] = o[0];
				y[i] = o[1];
			}
			final double[] cx = clusters(x, 0.5 * fit.model.width), cy = clusters(y, 0.5 * fit.model.height);
			return new Geometry(cx.length, cy.length, overlap(cx, fit.model.width), overlap(cy, fit.model.height));
		}

		/** Sorted positions grouped where they lie within tol of the previous one: the group means. */
		private static double[] clusters(final double[] v, final double tol) {
			final double[] s = v.clone();
			Arrays.sort(s);
			final List<Double> out = new ArrayList<>();
			double sum = s[0];
			int k = 1;
			for (int i = 1; i <= s.length; i++) {
				if (i < s.length && s[i] - s[i - 1] <= tol) {
					sum += s[i];
					k++;
					continue;
				}
				out.add(sum / k);
				if (i < s.length) {
					sum = s[i];
					k = 1;
				}
			}
			final double[] r = new double[out.size()];
			for (int i = 0; i < r.length; i++) r[i] = out.get(i);
			return r;
		}

		/** The smallest overlap fraction between neighbouring columns (rows); 0 for a single one. */
		private static double overlap(final double[] c, final int size) {
			if (c.length < 2) return 0;
			double min = 1;
			for (int i = 1; i < c.length; i++) min = Math.min(min, Math.max(0, (size - (c[i] - c[i - 1])) / size));
			return min;
		}

		@Override
		public String toString() {
			return f("%d x %d tiles, overlap %.0f%% in x and %.0f%% in y", cols, rows, 100 * overlapX, 100 * overlapY);
		}
	}
}
