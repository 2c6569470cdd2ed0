package org.overlaplens.report;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.overlaplens.analysis.BandRegression;

/** report.html's words (issue 16): the headline and the next step follow the verdict; Table 2 read in a sentence. */
class VerdictTextTest {

	private static Map<String, Object> verdictOf(final String decision) {
		final Map<String, Object> v = new LinkedHashMap<>();
		v.put("decision", decision);
		v.put("reasons", Collections.singletonList("reason of " + decision));
		v.put("next_step", "next step of " + decision);
		v.put("correction_max_px", 0.123);
		return v;
	}

	private static String page(final String decision) {
		final HtmlReport r = new HtmlReport("t");
		VerdictText.verdict(r, verdictOf(decision), decision);
		r.section("Result").paragraph(VerdictText.afterwards(decision, "the tiles now fit to 0.31 px (as written in " +
			"corrected.xml)"));
		return r.toHtml();
	}

	@Test
	void eachDecisionGetsTextThatFollowsIt() {
		for (final String d : new String[] { "apply", "no_distortion", "insufficient_data", "misfit" }) {
			final String html = page(d);
			assertTrue(!html.contains("unknown decision"), d + " has its own headline");
			assertTrue(html.contains("class=\"verdict " + d + "\""), d);
			assertTrue(html.contains("reason of " + d) && html.contains("next step of " + d), d);
			assertTrue(html.indexOf("id=\"verdict\"") < html.indexOf("<ol>"), "the verdict comes before the contents");
			assertEquals(d.equals("apply"), html.contains("re-running the montage is optional"), d + ": 'optional' only " +
				"for apply");
		}
		assertTrue(page("apply").contains("use it"));
		assertTrue(page("no_distortion").contains("leave the project as it is"));
		assertTrue(page("insufficient_data").contains("do not apply") && page("insufficient_data").contains(
			"do not use it"));
		final HtmlReport none = new HtmlReport("t");
		VerdictText.verdict(none, null, "unknown");
		assertTrue(none.toHtml().contains("no verdict"));
	}

	@Test
	void saysTheTilesFitOnlyWhenTheFittedPlacementsWereWritten() {
		final Map<String, Object> cp = new java.util.LinkedHashMap<>(), result = new java.util.LinkedHashMap<>();
		cp.put("placements", "fitted");
		cp.put("raw_inlier_rms_px", 3.1);
		cp.put("inlier_rms_px", 0.594);
		result.put("corrected_project", cp);
		final String fits = VerdictText.fitsAsWritten(result);
		assertEquals("the tiles now fit to 0.59 px (as written in corrected.xml; 3.10 px in the input project)", fits);
		assertTrue(VerdictText.afterwards("apply", fits).contains("re-running the montage is optional"));
		cp.put("placements", "kept");
		cp.put("inlier_rms_px", null);
		assertEquals(null, VerdictText.fitsAsWritten(result));
		final String kept = VerdictText.afterwards("apply", null);
		assertTrue(kept.contains("keeps the project's tile positions") && kept.contains("run the montage alignment") &&
			!kept.contains("optional") && !kept.contains("fit"), kept);
	}

	@Test
	void table2IsReadInASentence() {
		assertTrue(VerdictText.table2(new ArrayList<>(), "apply").contains("says nothing"));
		// 400 points over a 300 px region: dx = 0.004 x, dy = 0.004 y (a magnification difference) or noise alone
		final int n = 400;
		final double[] x = new double[n], y = new double[n], trend = new double[n], trendY = new double[n],
			noise = new double[n];
		final java.util.Random rnd = new java.util.Random(5);
		for (int i = 0; i < n; i++) {
			x[i] = 300 * rnd.nextDouble();
			y[i] = 300 * rnd.nextDouble();
			noise[i] = 0.2 * rnd.nextGaussian();
			trend[i] = 0.004 * x[i] + noise[i];
			trendY[i] = 0.004 * y[i] + noise[i];
		}
		final List<BandRegression.Band> withTrend = BandRegression.compute(Collections.singletonList(
			new org.overlaplens.analysis.PairDifferences("T0T1", x, y, trend, trendY)), 300, 300, 4),
			without = BandRegression.compute(Collections.singletonList(new org.overlaplens.analysis.PairDifferences(
				"T0T1", x, y, noise, noise)), 300, 300, 4);
		final String t = VerdictText.table2(withTrend, "apply"), u = VerdictText.table2(without, "no_distortion");
		assertTrue(t.contains("8 of the 8 bands") && t.contains("the distortion the fit measured"), t);
		assertTrue(u.contains("No trend beyond noise"), u);
		assertTrue(VerdictText.table2(withTrend, "no_distortion").contains("compare with the uncertainty map"));
	}
}
