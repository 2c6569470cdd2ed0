package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.report.ReportTables;

/** report.html as an estimate run writes it (issue 16): the verdict first, one naming of tiles, every figure, the model choice explained. */
class EstimateOutputsTest {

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
		final int at = html.indexOf(ReportTables.MODEL_CHOICE);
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

	private static int count(final String s, final String what) {
		int n = 0;
		for (int i = s.indexOf(what); i >= 0; i = s.indexOf(what, i + 1)) n++;
		return n;
	}
}
