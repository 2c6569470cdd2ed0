package org.overlaplens.report;

import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.Base64;
import java.util.List;

import org.overlaplens.plot.Png;

/**
 * One self-contained HTML page (figures embedded as PNG data URIs, no scripts, no external files), built
 * section by section in the order the pipeline ran. Everything the user sees is escaped.
 */
public final class HtmlReport {

	private final String title;
	private final StringBuilder body = new StringBuilder();
	/** The verdict, shown under the title before the contents. */
	private final StringBuilder top = new StringBuilder();
	private final List<String> toc = new ArrayList<>();
	private String footer;

	public HtmlReport(final String title) {
		this.title = title;
	}

	public HtmlReport section(final String heading) {
		final String id = "s" + toc.size();
		toc.add("<li><a href=\"#" + id + "\">" + escape(heading) + "</a></li>");
		body.append("<h2 id=\"").append(id).append("\">").append(escape(heading)).append("</h2>\n");
		return this;
	}

	public HtmlReport subsection(final String heading) {
		body.append("<h3>").append(escape(heading)).append("</h3>\n");
		return this;
	}

	public HtmlReport paragraph(final String text) {
		body.append("<p>").append(escape(text)).append("</p>\n");
		return this;
	}

	/**
	 * The verdict box, first on the page (under the title, before the contents): decision (a CSS class too:
	 * apply, no_distortion, insufficient_data), a headline, the reasons, and the next step; id "verdict" so a browser test can find it.
	 */
	public HtmlReport verdict(final String decision, final String headline, final List<String> reasons,
		final String nextStep)
	{
		final String cls = decision.replaceAll("[^a-z_]", "");
		top.append("<div id=\"verdict\" class=\"verdict ").append(cls).append("\">\n<p class=\"decision\">Verdict: <b>")
			.append(escape(decision)).append("</b> - ").append(escape(headline)).append("</p>\n");
		if (!reasons.isEmpty()) {
			top.append("<ul>\n");
			for (final String r : reasons) top.append("<li>").append(escape(r)).append("</li>\n");
			top.append("</ul>\n");
		}
		if (nextStep != null && !nextStep.isEmpty()) top.append("<p><b>Next step:</b> ").append(escape(nextStep)).append(
			"</p>\n");
		top.append("</div>\n");
		return this;
	}

	/** A line at the foot of the page (the software that wrote it). */
	public HtmlReport footer(final String text) {
		footer = text;
		return this;
	}

	public HtmlReport code(final String text) {
		body.append("<pre>").append(escape(text)).append("</pre>\n");
		return this;
	}

	public HtmlReport warnings(final List<String> warnings) {
		if (warnings.isEmpty()) {
			body.append("<p class=\"ok\">No warnings.</p>\n");
			return this;
		}
		body.append("<ul class=\"warn\">\n");
		for (final String w : warnings) body.append("<li>").append(escape(w)).append("</li>\n");
		body.append("</ul>\n");
		return this;
	}

	/** A table; header cells are column names, each row as many cells (numbers formatted by the caller). */
	public HtmlReport table(final List<String> header, final List<List<String>> rows) {
		return table(header, rows, java.util.Collections.<Integer> emptySet());
	}

	/** As {@link #table(List, List)}, the rows with these indices highlighted (a tile that stands out). */
	public HtmlReport table(final List<String> header, final List<List<String>> rows,
		final java.util.Set<Integer> highlighted)
	{
		body.append("<table>\n<tr>");
		for (final String h : header) body.append("<th>").append(escape(h)).append("</th>");
		body.append("</tr>\n");
		for (int i = 0; i < rows.size(); i++) {
			final List<String> r = rows.get(i);
			body.append(highlighted.contains(i) ? "<tr class=\"high\">" : "<tr>");
			for (final String c : r) body.append("<td>").append(escape(c)).append("</td>");
			body.append("</tr>\n");
		}
		body.append("</table>\n");
		return this;
	}

	/**
	 * As {@link #table(List, List, java.util.Set)}, but only the first {@code shown} rows open; the rest in a folded
	 * {@code <details>} with the summary line (a table of hundreds of tiles stays readable).
	 */
	public HtmlReport table(final List<String> header, final List<List<String>> rows,
		final java.util.Set<Integer> highlighted, final int shown, final String summary)
	{
		if (rows.size() <= shown) return table(header, rows, highlighted);
		final java.util.Set<Integer> rest = new java.util.HashSet<>();
		for (final int i : highlighted) if (i >= shown) rest.add(i - shown);
		table(header, rows.subList(0, shown), highlighted);
		body.append("<details><summary>").append(escape(summary)).append("</summary>\n");
		table(header, rows.subList(shown, rows.size()), rest);
		body.append("</details>\n");
		return this;
	}

	public HtmlReport figure(final BufferedImage image, final String caption) {
		return figure(Png.encode(image), caption);
	}

	/** A figure already encoded as PNG (the bytes its file holds: encoding is most of a small report's time). */
	public HtmlReport figure(final byte[] png, final String caption) {
		body.append("<figure><img alt=\"").append(escape(caption)).append("\" src=\"data:image/png;base64,")
			.append(Base64.getEncoder().encodeToString(png)).append("\"><figcaption>").append(escape(caption))
			.append("</figcaption></figure>\n");
		return this;
	}

	public String toHtml() {
		final StringBuilder sb = new StringBuilder(body.length() + 4096);
		sb.append("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>").append(escape(title))
			.append("</title>\n<style>\n")
			.append("body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}\n")
			.append("table{border-collapse:collapse;margin:0.5em 0 1.5em}td,th{border:1px solid #bbb;padding:2px 8px;")
			.append("text-align:right;font-variant-numeric:tabular-nums}th{background:#eee}\n")
			.append("td:first-child,th:first-child{text-align:left}pre{background:#f4f4f4;padding:0.6em;overflow-x:auto;")
			.append("white-space:pre-wrap}\nfigure{margin:1em 0}img{max-width:100%;border:1px solid #ddd}")
			.append("figcaption{font-size:90%;color:#555}\n.warn li{color:#a40}.ok{color:#070}\n")
			.append(".verdict{border:2px solid #888;border-radius:6px;padding:0.3em 1em;margin:1em 0}")
			.append(".verdict .decision{font-size:125%}.apply{border-color:#2a7;background:#efe}")
			.append(".no_distortion{border-color:#48c;background:#eef4ff}.insufficient_data{border-color:#c70;")
			.append("background:#fff4e6}.misfit{border-color:#c33;background:#fdecec}\ntr.high td{background:#fde2e2}footer{margin-top:3em;font-size:85%;color:#666}\n")
			.append("</style></head><body>\n<h1>").append(escape(title)).append("</h1>\n").append(top).append("<ol>\n");
		for (final String t : toc) sb.append(t).append('\n');
		sb.append("</ol>\n").append(body);
		if (footer != null) sb.append("<footer>").append(escape(footer)).append("</footer>\n");
		sb.append("</body></html>\n");
		return sb.toString();
	}

	public static String escape(final String s) {
		final StringBuilder sb = new StringBuilder(s.length());
		for (int i = 0; i < s.length(); i++) {
			final char c = s.charAt(i);
			switch (c) {
				case '<': sb.append("&lt;"); break;
				case '>': sb.append("&gt;"); break;
				case '&': sb.append("&amp;"); break;
				case '"': sb.append("&quot;"); break;
				default: sb.append(c);
			}
		}
		return sb.toString();
	}
}
