package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.analysis.BandRegression;
import org.overlaplens.fit.LensFit;
import org.overlaplens.fit.OffsetSweep;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.report.HtmlReport;

/** report.html (issue 16): the verdict first, text that follows it, units, one naming of tiles, the tables. */
class EstimateReportTest {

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
		EstimateReport.verdict(r, verdictOf(decision), decision);
		r.section("Result").paragraph(EstimateReport.afterwards(decision, "the tiles now fit to 0.31 px (as written in " +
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
		EstimateReport.verdict(none, null, "unknown");
		assertTrue(none.toHtml().contains("no verdict"));
	}

	@Test
	void saysTheTilesFitOnlyWhenTheFittedPlacementsWereWritten() {
		final Map<String, Object> cp = new java.util.LinkedHashMap<>(), result = new java.util.LinkedHashMap<>();
		cp.put("placements", "fitted");
		cp.put("raw_inlier_rms_px", 3.1);
		cp.put("inlier_rms_px", 0.594);
		result.put("corrected_project", cp);
		final String fits = EstimateReport.fitsAsWritten(result);
		assertEquals("the tiles now fit to 0.59 px (as written in corrected.xml; 3.10 px in the input project)", fits);
		assertTrue(EstimateReport.afterwards("apply", fits).contains("re-running the montage is optional"));
		cp.put("placements", "kept");
		cp.put("inlier_rms_px", null);
		assertEquals(null, EstimateReport.fitsAsWritten(result));
		final String kept = EstimateReport.afterwards("apply", null);
		assertTrue(kept.contains("keeps the project's tile positions") && kept.contains("run the montage alignment") &&
			!kept.contains("optional") && !kept.contains("fit"), kept);
	}

	@Test
	void theCorrectionIsGivenInPxAtTheCornersAndEdgeMidpoints() {
		final RadialDivisionModel m = RadialDivisionModel.division(1001, 801, 4e-9, 500, 400);
		final List<List<String>> rows = EstimateReport.corrections(m);
		assertEquals(9, rows.size());
		assertEquals("top left", rows.get(0).get(0));
		assertEquals("middle", rows.get(4).get(0));
		assertEquals("0.000", rows.get(4).get(5), "the centre does not move");
		final double[] c = new double[2];
		m.apply(1000, 800, c);
		assertEquals(Math.hypot(c[0] - 1000, c[1] - 800), Double.parseDouble(rows.get(8).get(5)), 0.0006,
			"bottom right");
		assertTrue(Double.parseDouble(rows.get(8).get(6)) < Double.parseDouble(rows.get(8).get(5)),
			"modulo affine is smaller: the scale is gone");
	}

	@Test
	void unitsGoWithTheParameters() {
		assertEquals(" px^-2", EstimateReport.unit("K"));
		assertEquals(" px^-4", EstimateReport.unit("K2"));
		assertEquals(" px", EstimateReport.unit("xc"));
		assertEquals("", EstimateReport.unit("a3"));
	}

	@Test
	void table2IsReadInASentence() {
		assertTrue(EstimateReport.table2(new ArrayList<>(), "apply").contains("says nothing"));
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
		final String t = EstimateReport.table2(withTrend, "apply"), u = EstimateReport.table2(without, "no_distortion");
		assertTrue(t.contains("8 of the 8 bands") && t.contains("the distortion the fit measured"), t);
		assertTrue(u.contains("No trend beyond noise"), u);
		assertTrue(EstimateReport.table2(withTrend, "no_distortion").contains("compare with the uncertainty map"));
	}

	/** A Table 2 band of 2 points is marked as too few, not shown with the r2 = 1 of a line through two points. */
	@Test
	void table2RowsWithTooFewPointsAreMarked() {
		final List<BandRegression.Band> bands = BandRegression.compute(Collections.singletonList(
			new org.overlaplens.analysis.PairDifferences("T0T1", new double[] { 10, 50 }, new double[] { 10, 20 },
				new double[] { 0.1, 0.7 }, new double[] { 0.2, 0.3 })), 300, 300, 4);
		BandRegression.Band two = null;
		for (final BandRegression.Band b : bands) if (b.n == 2 && b.direction.equals(BandRegression.HORIZONTAL)) two = b;
		assertTrue(two != null && Math.abs(two.r2 - 1) < 1e-9, "two points: r2 = 1");
		assertEquals("- (n < 5: too few points for a line)", EstimateReport.r2(two));
	}

	/** --model auto: every candidate's row filled or marked, the tile score shown, the loss cap explained. */
	@Test
	void theModelChoiceTableExplainsEveryCandidate(@TempDir final Path dir) throws Exception {
		ReportFixture.run();
		final EstimateOptions o = new EstimateOptions();
		o.project = ReportFixture.DIR.resolve("montage").resolve("project.xml");
		o.outDir = dir.resolve("auto");
		o.threads = 2;
		o.fit.model = org.overlaplens.fit.ModelChoice.AUTO;
		o.commandLine = Arrays.asList("estimate");
		final EstimateResult r = new EstimatePipeline(o, Progress.NONE).run();
		final String html = new String(Files.readAllBytes(r.report()), StandardCharsets.UTF_8);
		final int at = html.indexOf(EstimateReport.MODEL_CHOICE);
		assertTrue(at > 0, () -> "the model-choice table among " + Pattern.compile("<h3>[^<]*</h3>").matcher(html)
			.results().map(java.util.regex.MatchResult::group).collect(java.util.stream.Collectors.joining(" ")));
		final String table = html.substring(at, html.indexOf("</table>", at));
		assertTrue(table.contains("<th>tile score (px)</th>") && table.contains("<th>held-out rms, capped (px)</th>"), table);
		final java.util.regex.Matcher row = Pattern.compile("<tr[^>]*>(<td>.*?)</tr>").matcher(table);
		int rows = 0, chosen = 0, refused = 0;
		while (row.find()) {
			rows++;
			final List<String> cells = new ArrayList<>();
			final java.util.regex.Matcher cell = Pattern.compile("<td>(.*?)</td>").matcher(row.group(1));
			while (cell.find()) cells.add(cell.group(1));
			assertEquals(9, cells.size(), row.group(1));
			for (final String c : cells) assertFalse(c.isEmpty() || c.equals("NaN"), "a blank cell: " + row.group(1));
			final String decision = cells.get(8);
			if (decision.equals("chosen")) chosen++;
			else if (decision.startsWith("refused: ")) refused++;
			else assertTrue(decision.contains("standard error"), decision);
			if (!decision.equals("chosen") && !cells.get(7).equals("-")) assertTrue(Double.parseDouble(cells.get(7)) > 0);
		}
		assertEquals(7, rows, "division, division2, brown, polynomial d=2..5");
		assertEquals(1, chosen);
		assertTrue(refused >= 1, "the uncertain high degrees are refused, saying why");
		final String after = html.substring(html.indexOf("</table>", at));
		assertTrue(after.contains("loss cap of") && after.contains("can lie below the after rms"), "the cap explained");
		assertTrue(after.contains("The lens model: "), "the reason with the deciding tile score");
	}

	@Test
	void thePageFromARealRun() {
		final EstimateResult r = ReportFixture.run();
		final String html = ReportFixture.html();
		final String decision = String.valueOf(((Map<?, ?>) r.resultJson().get("verdict")).get("decision"));
		assertEquals("apply", decision, "the fixture has a distortion to find");
		// the verdict first: before the contents and every section
		final int verdict = html.indexOf("id=\"verdict\"");
		assertTrue(verdict > 0 && verdict < html.indexOf("<ol>") && verdict < html.indexOf("<h2"));
		assertTrue(html.contains("Verdict: <b>apply</b>"));
		// the method report named once by its title, then "the method's ..."
		assertEquals(1, count(html, "Robust Automation for Connectomics"));
		assertTrue(html.contains("the method&#39;s Table 2") || html.contains("The method's Table 2"));
		assertFalse(html.contains("spec/cli.md"));
		assertTrue(html.contains("docs/cli.md"));
		assertTrue(html.contains("px^-2"), "K with its unit");
		assertTrue(html.contains("<td>top left</td>") && html.contains("<td>right middle</td>"));
		// one tile naming: the tile table, and title (oid) everywhere else
		assertTrue(html.contains("<th>index</th><th>oid</th><th>title</th><th>file</th><th>position (px)</th>"));
		assertTrue(html.contains("<td>tile_r0_c0 (oid 5) - tile_r0_c1 (oid 6)</td>"), "pairs by title (oid)");
		assertFalse(Pattern.compile("<td>T\\d").matcher(html).find(), "no T0-style names in the tables");
		assertTrue(html.contains("<th>tile</th><th>matches</th><th>before median</th>"), "per-tile residuals");
		assertTrue(html.contains("<th>pair</th><th>matches</th><th>before median</th>"), "per-pair residuals");
		assertTrue(html.contains("How to read Table 2"));
		// every figure embedded
		assertEquals(r.figures().size(), count(html, "src=\"data:image/png;base64,"));
		for (final String f : new String[] { "correction_magnitude.png", "correction_uncertainty.png",
			"residual_vs_radius.png", "sweep.png" })
			assertTrue(r.figures().containsKey(f) && html.contains("(" + f + ")"), f);
		// reproduce: absolute paths
		final Matcher pre = Pattern.compile("<pre>([^<]*)</pre>").matcher(html);
		assertTrue(pre.find());
		assertTrue(pre.group(1).contains(" " + ReportFixture.DIR.resolve("montage").resolve("project.xml") + " "),
			pre.group(1));
		assertTrue(html.contains("<footer>Written by OverlapLens"));
	}

	@Test
	void aSweepCellThatRanOffIsNotTheBestWithoutSayingSo() {
		final LensFit fit = ReportFixture.run().fit();
		final List<OffsetSweep.Row> rows = Arrays.asList(new OffsetSweep.Row(0, 0, 5e-9, 400, 380, 0.30, 0.30, true, 40),
			new OffsetSweep.Row(4, 0, -1.3e-15, 162252, -28413, 0.20, 0.20, true, 90));
		final LayerEstimate.Sweep sweep = new LayerEstimate.Sweep("6", new double[] { 0, 4 }, new double[] { 0 }, rows);
		final Map<String, List<List<String>>> t = EstimateReport.tables(fit, new FourWayOverlapAnalysis(), sweep);
		final List<List<String>> s = t.get("Offset sweep");
		assertEquals("lowest objective that did not run off", s.get(1).get(0));
		assertEquals("0", s.get(1).get(1));
		assertTrue(s.get(2).get(0).contains("ran off"), s.toString());
	}

	@Test
	void theFooterShowsTheSoftware() {
		final Map<String, Object> result = new LinkedHashMap<>();
		final Map<String, Object> sw = new LinkedHashMap<>();
		sw.put("name", "OverlapLens");
		sw.put("version", "1.2.0");
		sw.put("commit", "abc1234");
		result.put("software", sw);
		assertEquals("Written by OverlapLens 1.2.0 (commit abc1234).", EstimateReport.footer(result));
		assertTrue(EstimateReport.footer(new LinkedHashMap<>()).startsWith("Written by OverlapLens "));
	}

	@Test
	void pairLabelsAreNamedByTitleAndOid() {
		assertEquals("T9", EstimateReport.pairName("T9", Collections.emptyList()), "unknown index: left as it is");
		assertEquals("x", EstimateReport.pairName("x", Arrays.asList()));
	}

	private static int count(final String s, final String what) {
		int n = 0;
		for (int i = s.indexOf(what); i >= 0; i = s.indexOf(what, i + 1)) n++;
		return n;
	}

	/** Hundreds of tiles: the per-tile residual rows sorted by after median, worst first; highlights follow. */
	@Test
	void aLongResidualTableIsSortedWorstFirst() {
		final List<List<String>> rows = new ArrayList<>();
		for (int i = 0; i < 400; i++) rows.add(Arrays.asList("tile " + i, "10", "1.000", "2.000", i == 7 ? "" : String
			.format(java.util.Locale.ROOT, "%.3f", (i * 37 % 400) / 100.0), "0.500"));
		final java.util.Set<Integer> high = new java.util.HashSet<>(Collections.singleton(11)); // 11 * 37 % 400 = 7
		EstimateReport.worstFirst(rows, high);
		assertEquals("3.990", rows.get(0).get(4));
		for (int i = 1; i < 399; i++) assertTrue(Double.parseDouble(rows.get(i - 1).get(4)) >= Double.parseDouble(rows
			.get(i).get(4)), "row " + i);
		assertEquals("tile 7", rows.get(399).get(0), "no after median: last");
		assertEquals(1, high.size());
		assertEquals("tile 11", rows.get(high.iterator().next()).get(0));
		final List<List<String>> few = new ArrayList<>(rows.subList(390, 400));
		final List<List<String>> copy = new ArrayList<>(few);
		EstimateReport.worstFirst(few, new java.util.HashSet<>());
		assertEquals(copy, few, "a short table keeps the project's order");
	}
}
