package org.overlaplens.plot;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.overlaplens.analysis.PatchStatistics;

/**
 * The report's Figure 1: one panel per tile pair ("(a) T0 and T1", ...), two panels a row; in each a dot
 * at every patch's mean (dx, dy) and orange horizontal and vertical bars of +- one standard deviation of
 * dx and dy. Panels keep their own ranges, as in the report; patches without matches are left out.
 */
public final class PatchStatsFigure {

	public static final Color DOT = new Color(31, 119, 180), BAR = new Color(255, 127, 14);
	private static final int PANEL_W = 400, PANEL_H = 300, MARGIN_L = 80, MARGIN_R = 30, MARGIN_T = 40,
		MARGIN_B = 62;

	private PatchStatsFigure() {}

	/** @param caption a line under the panels (e.g. the patch size and window), or null */
	public static BufferedImage render(final List<PatchStatistics.Patch> patches, final String caption) {
		return render(patches, caption, java.util.Collections.<String, String> emptyMap());
	}

	/**
	 * @param pairTitles a panel title per pair label (e.g. "T0T1" -> the two tiles' names); a pair not listed
	 *   is titled "T0 and T1"
	 */
	public static BufferedImage render(final List<PatchStatistics.Patch> patches, final String caption,
		final Map<String, String> pairTitles)
	{
		final Map<String, List<PatchStatistics.Patch>> byPair = new LinkedHashMap<>();
		for (final PatchStatistics.Patch p : patches) byPair.computeIfAbsent(p.pair, k -> new ArrayList<>()).add(p);
		final int panels = Math.max(1, byPair.size()), cols = Math.min(2, panels), rows = (panels + cols - 1) / cols;
		final int cw = MARGIN_L + PANEL_W + MARGIN_R, ch = MARGIN_T + PANEL_H + MARGIN_B;
		final BufferedImage img = Png.canvas(cols * cw + 10, rows * ch + (caption == null ? 10 : 34));
		final Graphics2D g = Png.graphics(img);
		final String dx = Png.delta(Axes.LABEL, "x (px)"), dy = Png.delta(Axes.LABEL, "y (px)");
		int k = 0;
		for (final Map.Entry<String, List<PatchStatistics.Patch>> e : byPair.entrySet()) {
			final int c = k % cols, r = k / cols;
			final Axes ax = new Axes(c * cw + MARGIN_L, r * ch + MARGIN_T, PANEL_W, PANEL_H);
			final List<double[]> pts = new ArrayList<>();
			for (final PatchStatistics.Patch p : e.getValue())
				if (p.n > 0) pts.add(new double[] { p.meanDx, p.meanDy, sdOr0(p.stdDx), sdOr0(p.stdDy) });
			final double[] xs = new double[pts.size() * 2], ys = new double[pts.size() * 2];
			for (int i = 0; i < pts.size(); i++) {
				final double[] q = pts.get(i);
				xs[2 * i] = q[0] - q[2];
				xs[2 * i + 1] = q[0] + q[2];
				ys[2 * i] = q[1] - q[3];
				ys[2 * i + 1] = q[1] + q[3];
			}
			ax.rangeOf(xs, ys, 0.08);
			ax.draw(g, "(" + (char) ('a' + k) + ") " + pairTitles.getOrDefault(e.getKey(), title(e.getKey())), dx, dy);
			ax.clip(g);
			g.setStroke(new BasicStroke(2f));
			g.setColor(BAR);
			for (final double[] q : pts) {
				g.draw(new Line2D.Double(ax.px(q[0] - q[2]), ax.py(q[1]), ax.px(q[0] + q[2]), ax.py(q[1])));
				g.draw(new Line2D.Double(ax.px(q[0]), ax.py(q[1] - q[3]), ax.px(q[0]), ax.py(q[1] + q[3])));
			}
			g.setColor(DOT);
			for (final double[] q : pts) g.fill(new Ellipse2D.Double(ax.px(q[0]) - 4, ax.py(q[1]) - 4, 8, 8));
			g.setClip(null);
			if (pts.isEmpty()) {
				g.setColor(Color.GRAY);
				g.setFont(Axes.LABEL);
				g.drawString("no matches in the region", ax.left + 20, ax.top + PANEL_H / 2);
			}
			k++;
		}
		if (caption != null) {
			g.setColor(Color.DARK_GRAY);
			g.setFont(Axes.LABEL);
			g.drawString(caption, 12, img.getHeight() - 12);
		}
		g.dispose();
		return img;
	}

	private static double sdOr0(final double sd) {
		return Double.isFinite(sd) ? sd : 0;
	}

	/** "T0T1" -> "T0 and T1", as the report's panel titles; other names unchanged. */
	static String title(final String pair) {
		final java.util.regex.Matcher m = java.util.regex.Pattern.compile("(T\\d+)(T\\d+)").matcher(pair);
		return m.matches() ? m.group(1) + " and " + m.group(2) : pair;
	}
}
