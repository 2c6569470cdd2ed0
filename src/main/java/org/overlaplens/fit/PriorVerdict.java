package org.overlaplens.fit;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * The verdict of a fit against a prior ({@code --prior}, issue 30), in the form of {@link Verdict}'s (result.json's
 * {@code verdict}: decision, reasons, next_step, correction sizes). The rules, in order:
 * <ol>
 * <li>insufficient_data: fewer than {@link Verdict#MIN_INLIERS} inliers.</li>
 * <li>prior_contradicted: the overlaps disagree with the prior beyond what a deviation explains - the fit with the
 * prior leaves a residual sigma above {@link Verdict#MISFIT_FACTOR} x the SIFT noise while the nearly free fit (the
 * smallest weight) fits {@link Verdict#MISFIT_RATIO} x closer at the noise floor; or the prior alone scores a held-out
 * rms {@link Verdict#MISFIT_RATIO} x the update's; or the deviation is significant and as large as {@link #CONTRADICTED_FRACTION} of the prior itself (rms over the tile modulo affine): another
 * camera, or a changed set-up. The correction written is the update, which the next step says not to trust blindly.</li>
 * <li>prior_holds: the cross-validation chose the prior unchanged (no weaker penalty scores better by one standard
 * error: the deviation is within what the overlaps can measure), or the deviation's max over the tile is below
 * {@link Verdict#SIZE_FLOOR_PX}.</li>
 * <li>drifted otherwise: how much (rms, max), where (the tile region of the largest deviation), and the updated
 * correction written.</li>
 * </ol>
 */
public final class PriorVerdict {

	public static final String HOLDS = "prior_holds", DRIFTED = "drifted", CONTRADICTED = "prior_contradicted",
		INSUFFICIENT = Verdict.Decision.INSUFFICIENT_DATA.label;
	/** A significant deviation at least this fraction of the prior's own rms contradicts it. */
	static final double CONTRADICTED_FRACTION = 0.5;

	public final String decision;
	public final List<String> reasons;
	public final String nextStep;
	public final double correctionMax, correctionRms;

	private PriorVerdict(final String decision, final List<String> reasons, final String nextStep, final double max,
		final double rms)
	{
		this.decision = decision;
		this.reasons = reasons;
		this.nextStep = nextStep;
		this.correctionMax = max;
		this.correctionRms = rms;
	}

	/** result.json's verdict of any fit: this one with a prior, else {@link Verdict}'s. */
	public static Map<String, Object> json(final LensFit fit) {
		return fit.prior == null ? Verdict.of(fit).toJson() : of(fit).toJson();
	}

	/** The console's lines of any fit. */
	public static String summary(final LensFit fit) {
		if (fit.prior == null) return Verdict.of(fit).summary();
		final PriorVerdict v = of(fit);
		return "verdict: " + v.decision + " (" + String.join("; ", v.reasons) + ")" + "\n  next step: " + v.nextStep;
	}

	public static PriorVerdict of(final LensFit fit) {
		final PriorFit.Record p = fit.prior;
		if (p == null) throw new IllegalArgumentException("no prior");
		final double[] size = CorrectionUncertainty.affineFreeSize(fit.model);
		final double dev = p.deviation[1], u = p.uncertainty[1];
		final List<String> reasons = new ArrayList<>();
		final String deviation = f("deviation from the prior %.3f px max, %.3f px rms over the tile modulo affine, its " +
			"uncertainty %.3f px max (the prior %.3f px rms, %.3f px max; held-out rms %.3f px with the prior alone, " +
			"%.3f px updated)", dev, p.deviation[0], u, p.priorSize[0], p.priorSize[1], p.heldoutPrior, p.heldoutChosen);
		final boolean high = fit.residualSigma > Verdict.MISFIT_FACTOR * Verdict.SIFT_NOISE_PX;
		final boolean freeFits = p.sigmaFree * Verdict.MISFIT_RATIO < fit.residualSigma && p.sigmaFree <= Verdict
			.MISFIT_FACTOR * Verdict.SIFT_NOISE_PX;
		// the cross-validation's own test: it keeps the prior unless the prior alone scores worse than the best weight
		// by more than one standard error (the deviation's uncertainty, in the units the overlaps can check)
		final boolean significant = !p.unchanged && dev >= Verdict.SIZE_FLOOR_PX;
		final boolean misfits = significant && p.heldoutPrior > Verdict.MISFIT_RATIO * p.heldoutChosen;
		final boolean large = significant && (misfits || p.deviation[0] >= CONTRADICTED_FRACTION * p.priorSize[0]);
		final String d, next;
		if (fit.inliers < Verdict.MIN_INLIERS) {
			d = INSUFFICIENT;
			reasons.add(f("too few inliers: %d, the deviation needs %d or more", fit.inliers, Verdict.MIN_INLIERS));
			next = "more matches per overlap (more texture or contrast), then run estimate again with --prior";
		}
		else if ((high && freeFits) || large) {
			d = CONTRADICTED;
			reasons.add(high && freeFits ? f("residual sigma %.3f px per coordinate with the prior and its deviation, " +
				"while the nearly free fit reaches %.3f px: the overlaps disagree with the prior beyond a deviation",
				fit.residualSigma, p.sigmaFree) : misfits ? f("the prior alone leaves held-out rms %.3f px, %.1f x the " +
					"updated %.3f px: the overlaps disagree with the prior beyond a drift", p.heldoutPrior, p.heldoutPrior /
						p.heldoutChosen, p.heldoutChosen) : f("the deviation is %.0f%% of the prior itself (rms): the " +
							"overlaps disagree with the prior beyond a drift", 100 * p.deviation[0] / p.priorSize[0]));
			reasons.add(deviation);
			next = "check that " + p.source + " is this camera's calibration and the set-up (magnification, binning, " +
				"camera) has not changed; then run estimate without --prior (its verdict says whether these overlaps pin " +
				"the lens), or calibrate again (java -jar target/overlap-lens.jar plan shows which montage does)";
		}
		else if (!significant) {
			d = HOLDS;
			reasons.add(deviation + (p.unchanged ? ": the cross-validation keeps the prior unchanged (no weaker " +
				"penalty scores better by one standard error)" : f(": below %.1f px", Verdict.SIZE_FLOOR_PX)));
			next = "the prior still holds" + (p.unchanged ? " and corrected.xml carries it unchanged" : " (corrected.xml " +
				"carries it with the insignificant update)") + "; keep using it for this camera";
		}
		else {
			d = DRIFTED;
			reasons.add(deviation + ": significant (the cross-validation rejects the prior alone by more than one " +
				"standard error)" + where(fit));
			next = "use the updated correction (corrected.xml, or java -jar overlap-lens.jar apply PROJECT.xml --model " +
				"result.json --out CORRECTED.xml); give this result.json as --prior for the next sections";
		}
		return new PriorVerdict(d, reasons, next, size[1], size[0]);
	}

	/** Where the deviation is largest: ", largest near the top-left corner" (a 3 x 3 division of the tile). */
	private static String where(final LensFit fit) {
		final org.overlaplens.model.PolynomialModel dv = ((org.overlaplens.model.PriorDeviationModel) fit.model)
			.deviation();
		final double[][] pts = org.overlaplens.model.FieldError.grid(dv.width, dv.height, 21);
		final double[][] v = new double[pts.length][2];
		for (int i = 0; i < pts.length; i++) dv.apply(pts[i][0], pts[i][1], v[i]);
		for (int i = 0; i < pts.length; i++) {
			v[i][0] -= pts[i][0];
			v[i][1] -= pts[i][1];
		}
		final double[][] a = org.overlaplens.model.FieldError.affineFit(pts, v);
		int arg = 0;
		double best = -1;
		for (int i = 0; i < pts.length; i++) {
			final double rx = v[i][0] - org.overlaplens.model.FieldError.evaluate(a[0], pts[i]), ry = v[i][1] - org
				.overlaplens.model.FieldError.evaluate(a[1], pts[i]), r = Math.hypot(rx, ry);
			if (r > best) {
				best = r;
				arg = i;
			}
		}
		final int cx = Math.min(2, (int) (3 * pts[arg][0] / dv.width)), cy = Math.min(2, (int) (3 * pts[arg][1] / dv.height));
		final String[] rows = { "top", "middle", "bottom" }, cols = { "left", "centre", "right" };
		final String region = cx == 1 && cy == 1 ? "the centre" : cy == 1 ? "the " + cols[cx] + " edge" : cx == 1 ? "the " +
			rows[cy] + " edge" : "the " + rows[cy] + "-" + cols[cx] + " corner";
		return f(", largest (%.3f px) near %s of the tile", best, region);
	}

	public Map<String, Object> toJson() {
		final Map<String, Object> m = new LinkedHashMap<>();
		m.put("decision", decision);
		m.put("reasons", new ArrayList<Object>(reasons));
		m.put("next_step", nextStep);
		m.put("correction_max_px", correctionMax);
		m.put("correction_rms_px", correctionRms);
		return m;
	}

	private static String f(final String format, final Object... args) {
		return String.format(Locale.ROOT, format, args);
	}
}
