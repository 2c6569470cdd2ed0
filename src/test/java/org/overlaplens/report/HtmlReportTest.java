package org.overlaplens.report;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.util.Arrays;
import java.util.Collections;

import org.junit.jupiter.api.Test;

class HtmlReportTest {

	@Test
	void pageIsSelfContainedAndEscaped() {
		final HtmlReport r = new HtmlReport("Lens <distortion>");
		r.section("Inputs").table(Arrays.asList("file", "sha256"), Collections.singletonList(Arrays.asList("a&b.xml",
			"00ff")));
		r.section("Figures").figure(new BufferedImage(4, 3, BufferedImage.TYPE_INT_RGB), "a \"tiny\" figure");
		r.warnings(Collections.singletonList("centre <not> pinned"));
		final String html = r.toHtml();
		assertTrue(html.contains("<title>Lens &lt;distortion&gt;</title>"));
		assertTrue(html.contains("<td>a&amp;b.xml</td>"));
		assertTrue(html.contains("src=\"data:image/png;base64,iVBORw0KGgo"), "PNG embedded as a data URI");
		assertTrue(html.contains("centre &lt;not&gt; pinned"));
		assertFalse(html.contains("<script"), "no scripts");
		assertFalse(html.matches("(?s).*(src|href)=\"(http|file|/).*"), "no external resources");
	}

	@Test
	void theVerdictComesUnderTheTitleBeforeTheContents() {
		final HtmlReport r = new HtmlReport("t");
		r.section("Result").paragraph("body");
		r.verdict("no_distortion", "leave <it>", Arrays.asList("small", "not significant"), "nothing to do");
		r.footer("Written by OverlapLens 1.0");
		final String html = r.toHtml();
		final int v = html.indexOf("<div id=\"verdict\" class=\"verdict no_distortion\">");
		assertTrue(v > html.indexOf("</h1>") && v < html.indexOf("<ol>") && v < html.indexOf("<h2"), html);
		assertTrue(html.contains("Verdict: <b>no_distortion</b> - leave &lt;it&gt;"));
		assertTrue(html.contains("<li>not significant</li>") && html.contains("<b>Next step:</b> nothing to do"));
		assertTrue(html.indexOf("<footer>Written by OverlapLens 1.0</footer>") > html.indexOf("body"));
	}

	@Test
	void highlightedRowsStandOut() {
		final String html = new HtmlReport("t").table(Arrays.asList("tile", "after"), Arrays.asList(Arrays.asList("a",
			"0.2"), Arrays.asList("b", "3.1")), Collections.singleton(1)).toHtml();
		assertTrue(html.contains("<tr><td>a</td>") && html.contains("<tr class=\"high\"><td>b</td>"), html);
	}

	@Test
	void aLongTableShowsItsFirstRowsAndFoldsTheRest() {
		final java.util.List<java.util.List<String>> rows = new java.util.ArrayList<>();
		for (int i = 0; i < 30; i++) rows.add(Arrays.asList("t" + i, "0." + i));
		final String html = new HtmlReport("t").table(Arrays.asList("tile", "after"), rows, new java.util.HashSet<>(Arrays
			.asList(2, 25)), 20, "10 more tiles").toHtml();
		final int fold = html.indexOf("<details><summary>10 more tiles</summary>");
		assertTrue(fold > html.indexOf("<td>t19</td>") && fold < html.indexOf("<td>t20</td>"), html);
		assertTrue(html.contains("<tr class=\"high\"><td>t2</td>") && html.contains("<tr class=\"high\"><td>t25</td>"));
		assertTrue(html.indexOf("</details>") > html.indexOf("<td>t29</td>"));
		final String short_ = new HtmlReport("t").table(Arrays.asList("tile"), rows.subList(0, 20), Collections
			.<Integer> emptySet(), 20, "none").toHtml();
		assertFalse(short_.contains("<details>"));
	}
}
