package org.overlaplens.report;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.overlaplens.analysis.BandRegression;

/**
 * What the page says the run means: the verdict box's headline, what to do with corrected.xml afterwards,
 * and the method's Table 2 read in a sentence. Words follow result.json's verdict, never the other way.
 */
public final class VerdictText {

	private VerdictText() {}

	/** The verdict box: result.json's verdict, with a headline that says what it means for the project. */
	static void verdict(final HtmlReport r, final Map<?, ?> v, final String decision) {
		if (v == null) {
			r.verdict("unknown", "this result.json has no verdict", java.util.Collections.<String> emptyList(), null);
			return;
		}
		final List<String> reasons = new ArrayList<>();
		if (v.get("reasons") instanceof List) for (final Object x : (List<?>) v.get("reasons")) reasons.add(String
			.valueOf(x));
		final double max = v.get("correction_max_px") instanceof Number ? ((Number) v.get("correction_max_px"))
			.doubleValue() : Double.NaN;
		final String headline;
		switch (decision) {
			case "apply":
				headline = String.format(Locale.ROOT, "the correction (%.3f px at most over the tile, modulo an affine) " +
					"is significant: use it.", max);
				break;
			case "no_distortion":
				headline = String.format(Locale.ROOT, "no distortion worth correcting (%.3f px at most over the tile, " +
					"modulo an affine): leave the project as it is.", max);
				break;
			case "insufficient_data":
				headline = "these overlaps cannot tell this correction from a wrong one: do not apply it.";
				break;
			case "misfit":
				headline = "this model does not fit the matches (another fits them much closer, or the residuals are far " +
					"above the noise): its correction is biased, do not apply it.";
				break;
			case "prior_holds":
				headline = "the prior calibration (--prior) still holds: these overlaps measure no change of the lens.";
				break;
			case "drifted":
				headline = String.format(Locale.ROOT, "the lens drifted from the prior calibration (--prior): use the " +
					"updated correction (%.3f px at most over the tile, modulo an affine).", max);
				break;
			case "prior_contradicted":
				headline = "these overlaps contradict the prior calibration (--prior): another camera or a changed set-up?";
				break;
			default:
				headline = "unknown decision";
		}
		r.verdict(decision, headline, reasons, v.get("next_step") == null ? null : String.valueOf(v.get("next_step")));
	}

	/**
	 * "the tiles now fit to X px (as written in corrected.xml)", X the inlier matches' rms distance measured
	 * through corrected.xml's transforms and placements (result.json's corrected_project), or null when the
	 * placements were not all written (then the tiles are where the project had them).
	 */
	public static String fitsAsWritten(final Map<String, Object> result) {
		final Object cp = result.get("corrected_project");
		if (!(cp instanceof Map) || !"fitted".equals(((Map<?, ?>) cp).get("placements"))) return null;
		final Object x = ((Map<?, ?>) cp).get("inlier_rms_px"), raw = ((Map<?, ?>) cp).get("raw_inlier_rms_px");
		if (!(x instanceof Number) || !Double.isFinite(((Number) x).doubleValue())) return null;
		return String.format(Locale.ROOT, "the tiles now fit to %.2f px (as written in corrected.xml%s)", ((Number) x)
			.doubleValue(), raw instanceof Number ? String.format(Locale.ROOT, "; %.2f px in the input project", ((Number) raw)
				.doubleValue()) : "");
	}

	/**
	 * What to do with corrected.xml, following the verdict: "re-running the montage is optional" only for apply
	 * with the fitted placements written ({@link #fitsAsWritten}, null when they were not).
	 */
	static String afterwards(final String decision, final String fitsAsWritten) {
		switch (decision) {
			case "apply":
				if (fitsAsWritten != null) return "Use corrected.xml: " + fitsAsWritten + "; re-running the montage is " +
					"optional.";
				return "corrected.xml keeps the project's tile positions: open it in TrakEM2 and run the montage alignment.";
			case "no_distortion":
				return "corrected.xml was written all the same, but its correction is below what a user can see: keep " +
					"working with the original project.";
			case "insufficient_data":
				return "corrected.xml was written all the same, but do not use it: its correction is not supported by " +
					"these data (see the verdict's next step).";
			case "misfit":
				return "corrected.xml was written all the same, but do not use it: its correction is biased (see the " +
					"verdict's next step for the model that fits).";
			case "prior_holds":
			case "drifted":
				return "Use corrected.xml: it carries the " + ("drifted".equals(decision) ? "updated" : "prior's") +
					" correction" + (fitsAsWritten == null ? "." : "; " + fitsAsWritten + ".");
			case "prior_contradicted":
				return "corrected.xml was written all the same, but do not use it before checking the prior (see the " +
					"verdict's next step).";
			default:
				return "This result.json has no verdict: judge the correction by its uncertainty below before using " +
					"corrected.xml.";
		}
	}

	/** The method's Table 2 in a sentence: do the pairs disagree in proportion to position? */
	static String table2(final List<BandRegression.Band> bands, final String decision) {
		int n = 0, significant = 0;
		final List<Double> slopes = new ArrayList<>();
		for (final BandRegression.Band b : bands) {
			// a line through 2 to 4 points fits them (r2 near 1) without saying anything
			if (!Double.isFinite(b.slope) || b.n < ReportTables.BAND_MIN_POINTS) continue;
			n++;
			slopes.add(Math.abs(b.slope));
			if (Double.isFinite(b.slopeStdError) && Math.abs(b.slope) > 3 * b.slopeStdError) significant++;
		}
		if (n == 0) return "How to read Table 2: each row fits the pair's difference against position in one band. " +
			"No band here has the 5 matches a slope needs (the 4-way overlap is too small): it says nothing.";
		java.util.Collections.sort(slopes);
		final double median = slopes.get(slopes.size() / 2);
		final String reading = String.format(Locale.ROOT, "How to read Table 2: each row fits the pair's difference " +
			"(dx across horizontal bands, dy across vertical ones) against position. Without distortion the difference " +
			"is a constant (slope 0); a radial distortion makes it grow across the overlap, the slope being the two " +
			"tiles' difference in local magnification. Here %d of the %d bands with 5 or more matches have a slope beyond 3 " +
			"standard errors; their median |slope| is %.2g px per px (%.2f px over 100 px).", significant, n, median, 100 *
				median);
		final boolean trend = significant * 2 >= n;
		if (decision.equals("apply")) return reading + (trend ? " That is the distortion the fit measured." :
			" Most bands show no trend on their own: the fit over all overlaps sees more than these small bands.");
		return reading + (trend ? " The bands trend although the verdict is " + decision + ": compare with the " +
			"uncertainty map before concluding." : " No trend beyond noise, as the verdict says.");
	}
}
