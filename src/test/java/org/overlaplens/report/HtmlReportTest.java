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
}
