package org.overlaplens.plot;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;

import org.overlaplens.util.NumberText;



/**
 * Heatmap panels over a (dx, dy) grid, as the report's Figures 2-5: one panel per quantity, each with
 * its colour bar (min and max labelled) and the marked cell outlined. Plain java.awt, headless.
 */
public final class HeatmapFigure {

	private static final int CELL = 22, PAD = 46, BAR = 14;

	private HeatmapFigure() {}

	/**
	 * values[panel][iy][ix] over xs (dx) and ys (dy); mark = {ix, iy} of the cell to outline (or null).
	 */
	public static BufferedImage draw(final String title, final String[] names, final double[][][] values,
		final double[] xs, final double[] ys, final int[] mark)
	{
		return draw(title, names, values, xs, ys, mark, null);
	}

	/**
	 * As {@link #draw(String, String[], double[][][], double[], double[], int[])}; cells with greyed[iy][ix]
	 * (or null) are drawn grey and crossed, left out of the colour ranges, and named in a note under the title.
	 */
	public static BufferedImage draw(final String title, final String[] names, final double[][][] values,
		final double[] xs, final double[] ys, final int[] mark, final boolean[][] greyed)
	{
		System.setProperty("java.awt.headless", "true");
		final int nx = xs.length, ny = ys.length;
		final int pw = PAD + nx * CELL + 10 + BAR + 70, ph = PAD + ny * CELL + 40;
		final int cols = Math.min(2, names.length), rows = (names.length + cols - 1) / cols;
		final BufferedImage img = new BufferedImage(cols * pw, rows * ph + 30, BufferedImage.TYPE_INT_RGB);
		final Graphics2D g = img.createGraphics();
		g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
		g.setColor(Color.WHITE);
		g.fillRect(0, 0, img.getWidth(), img.getHeight());
		g.setColor(Color.BLACK);
		g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 14));
		g.drawString(title, 10, 20);
		g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 11));
		if (greyed != null) g.drawString("grey, crossed: cells that ran off (left out of the colour scales)", 10, 34);
		for (int p = 0; p < names.length; p++) {
			final int x0 = (p % cols) * pw + PAD, y0 = 30 + (p / cols) * ph + 24;
			double lo = Double.POSITIVE_INFINITY, hi = Double.NEGATIVE_INFINITY;
			for (int iy = 0; iy < ny; iy++) for (int ix = 0; ix < nx; ix++) {
				final double v = values[p][iy][ix];
				if (!Double.isFinite(v) || (greyed != null && greyed[iy][ix])) continue;
				lo = Math.min(lo, v);
				hi = Math.max(hi, v);
			}
			if (!(hi > lo)) hi = lo + (Double.isFinite(lo) ? Math.max(1e-30, Math.abs(lo) * 1e-6) : 1);
			g.setColor(Color.BLACK);
			g.drawString(names[p], x0, y0 - 8);
			for (int iy = 0; iy < ny; iy++) for (int ix = 0; ix < nx; ix++) {
				final double v = values[p][iy][ix];
				final boolean grey = greyed != null && greyed[iy][ix];
				g.setColor(grey ? new Color(215, 215, 215) : Double.isFinite(v) ? colour(fraction(v, lo, hi)) : Color.GRAY);
				// dy grows upwards, as in the method's heatmaps
				final int cx = x0 + ix * CELL, cy = y0 + (ny - 1 - iy) * CELL;
				g.fillRect(cx, cy, CELL, CELL);
				if (grey) {
					g.setColor(new Color(150, 150, 150));
					g.drawLine(cx + 3, cy + 3, cx + CELL - 4, cy + CELL - 4);
					g.drawLine(cx + CELL - 4, cy + 3, cx + 3, cy + CELL - 4);
				}
			}
			if (mark != null) {
				g.setColor(Color.RED);
				g.setStroke(new BasicStroke(2.5f));
				g.drawRect(x0 + mark[0] * CELL + 1, y0 + (ny - 1 - mark[1]) * CELL + 1, CELL - 2, CELL - 2);
				g.setStroke(new BasicStroke(1f));
			}
			g.setColor(Color.BLACK);
			for (int ix = 0; ix < nx; ix += Math.max(1, nx / 6))
				g.drawString(fmt(xs[ix]), x0 + ix * CELL, y0 + ny * CELL + 13);
			for (int iy = 0; iy < ny; iy += Math.max(1, ny / 5))
				g.drawString(fmt(ys[iy]), x0 - 30, y0 + (ny - 1 - iy) * CELL + 15);
			g.drawString("dx", x0 + nx * CELL / 2, y0 + ny * CELL + 27);
			g.drawString("dy", x0 - 44, y0 - 8);
			final int bx = x0 + nx * CELL + 10, bh = ny * CELL;
			for (int k = 0; k < bh; k++) {
				g.setColor(colour(1 - (double) k / (bh - 1)));
				g.fillRect(bx, y0 + k, BAR, 1);
			}
			g.setColor(Color.BLACK);
			g.drawRect(bx, y0, BAR, bh);
			g.drawString(fmt(hi), bx + BAR + 3, y0 + 10);
			g.drawString(fmt(lo), bx + BAR + 3, y0 + bh);
		}
		g.dispose();
		return img;
	}

	/** (v - lo) / (hi - lo) without overflow: hi - lo is infinite for a range of -1e308 .. 1e308. */
	static double fraction(final double v, final double lo, final double hi) {
		return (0.5 * v - 0.5 * lo) / (0.5 * hi - 0.5 * lo);
	}

	/** A perceptually ordered dark-blue -> teal -> yellow ramp (viridis-like), t in [0, 1] (NaN: as 0). */
	static Color colour(final double t) {
		final double u = t > 0 ? Math.min(1, t) : 0;
		final double[][] stops = { { 68, 1, 84 }, { 59, 82, 139 }, { 33, 145, 140 }, { 94, 201, 98 }, { 253, 231, 37 } };
		final double s = u * (stops.length - 1);
		final int i = Math.min(stops.length - 2, (int) s);
		final double f = s - i;
		return new Color((int) Math.round(stops[i][0] + f * (stops[i + 1][0] - stops[i][0])),
			(int) Math.round(stops[i][1] + f * (stops[i + 1][1] - stops[i][1])),
			(int) Math.round(stops[i][2] + f * (stops[i + 1][2] - stops[i][2])));
	}

	static String fmt(final double v) {
		if (v == 0) return "0";
		final double a = Math.abs(v);
		if (a >= 1e5 || a < 1e-2) return NumberText.scientific(v, 2);
		if (a == Math.rint(a)) return Long.toString((long) v);
		return NumberText.significant(v, 3);
	}
}
