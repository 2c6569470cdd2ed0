package org.overlaplens.plot;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;

import org.overlaplens.util.NumberText;

/**
 * A scalar map over the tile (image coordinates, y down) on an n x n grid of points from pixel (0, 0) to
 * (width - 1, height - 1), row-major: filled colours with a colour bar, contour lines at round levels
 * (marching squares) and, optionally, the tile's grid drawn through a displacement field, magnified, as
 * TrakEM2's own lens correction shows it. Used for the size of the correction and for its uncertainty.
 */
public final class FieldMapFigure {

	private final String title, unit;
	private final int width, height, n;
	private final double[] values;
	private double[] du, dv;

	/** values[j * n + i] at ((width - 1) i / (n - 1), (height - 1) j / (n - 1)); unit for the colour bar. */
	public FieldMapFigure(final String title, final String unit, final int width, final int height, final int n,
		final double[] values)
	{
		if (n < 2 || values.length != n * n) throw new IllegalArgumentException("values must be n x n, n >= 2");
		this.title = title;
		this.unit = unit;
		this.width = width;
		this.height = height;
		this.n = n;
		this.values = values;
	}

	/** Overlay the tile's grid moved by (du, dv) px at the same points, magnified for visibility. */
	public FieldMapFigure distortedGrid(final double[] du, final double[] dv) {
		if (du.length != values.length || dv.length != values.length) throw new IllegalArgumentException(
			"displacements must be n x n");
		this.du = du;
		this.dv = dv;
		return this;
	}

	public BufferedImage render(final int imgWidth, final int imgHeight) {
		final BufferedImage img = Png.canvas(imgWidth, imgHeight);
		final Graphics2D g = Png.graphics(img);
		final double s = Math.min((imgWidth - 200.0) / width, (imgHeight - 110.0) / height);
		final int pw = (int) Math.round(width * s), ph = (int) Math.round(height * s);
		final Axes ax = new Axes(80, 40, pw, ph).range(0, width - 1, 0, height - 1).yDown();
		ax.draw(g, title, "x (px)", "y (px)");
		final double[] lohi = Axes.extent(values);
		final double lo = Double.isFinite(lohi[0]) ? lohi[0] : 0;
		final double hi = Double.isFinite(lohi[1]) && lohi[1] > lo ? lohi[1] : lo + 1;
		ax.clip(g);
		// each grid point colours the cell around it
		final double cw = (width - 1.0) / (n - 1), ch = (height - 1.0) / (n - 1);
		for (int j = 0; j < n; j++) for (int i = 0; i < n; i++) {
			final double v = values[j * n + i];
			g.setColor(Double.isFinite(v) ? HeatmapFigure.colour(HeatmapFigure.fraction(v, lo, hi)) : Color.GRAY);
			final double x0 = ax.px((i - 0.5) * cw), y0 = ax.py((j - 0.5) * ch);
			g.fill(new java.awt.geom.Rectangle2D.Double(x0, y0, ax.px((i + 0.5) * cw) - x0 + 0.5, ax.py((j + 0.5) *
				ch) - y0 + 0.5));
		}
		final double[] levels = Axes.ticks(lo, hi, 6);
		g.setStroke(new BasicStroke(1f));
		g.setColor(new Color(255, 255, 255, 200));
		final java.util.List<java.util.List<double[]>> lines = new java.util.ArrayList<>();
		for (final double level : levels) lines.add(contour(g, ax, level, cw, ch));
		final double mag = du == null ? Double.NaN : grid(g, ax, cw, ch);
		labelContours(g, ax, levels, lines);
		g.setClip(null);
		if (du != null) {
			g.setFont(Axes.TICK);
			g.setColor(Color.BLACK);
			g.drawString("black grid: the tile's pixels moved by the correction, magnified " + magnification(mag) + "x; " +
				"white lines: contours, labelled in " + unit, ax.left, ax.top + ax.height + 50);
		}
		colourBar(g, ax.left + pw + 20, ax.top, ph, lo, hi, levels);
		g.dispose();
		return img;
	}

	/**
	 * Each contour's value written on it (in a light box, as a map's contour labels): at the most interior points of
	 * its lines (up to 3, 200 px apart) whose label overlaps no other label; a level with no such point is left
	 * without one. The labels
	 * placed, as {level, x, y, width, height} of their boxes in image pixels, are kept in {@link #labels}.
	 */
	private void labelContours(final Graphics2D g, final Axes ax, final double[] levels,
		final java.util.List<java.util.List<double[]>> lines)
	{
		labels.clear();
		g.setFont(Axes.TICK);
		final java.awt.FontMetrics fm = g.getFontMetrics();
		for (int l = 0; l < levels.length; l++) {
			final String text = Axes.format(levels[l], levels);
			final double bw = fm.stringWidth(text) + 6, bh = fm.getAscent() + 4;
			// up to 3 labels a level, 200 px apart: a level can draw several lines (a ring around a dip, corners)
			final java.util.List<double[]> mine = new java.util.ArrayList<>();
			for (int round = 0; round < 3; round++) {
				double[] best = null;
				double bestDepth = -1;
				for (final double[] m : lines.get(l)) {
					final double x = m[0] - bw / 2, y = m[1] - bh / 2;
					// inside the map, clear of the colour bar, of the labels already placed and of this level's others
					final double depth = Math.min(Math.min(x - ax.left, ax.left + ax.width - x - bw), Math.min(y - ax.top,
						ax.top + ax.height - y - bh));
					if (depth < 2 || depth <= bestDepth || overlaps(x, y, bw, bh) || near(mine, x, y, 200)) continue;
					bestDepth = depth;
					best = new double[] { levels[l], x, y, bw, bh };
				}
				if (best == null) break;
				mine.add(best);
				labels.add(best);
				g.setColor(new Color(255, 255, 255, 215));
				g.fill(new java.awt.geom.Rectangle2D.Double(best[1], best[2], bw, bh));
				g.setColor(Color.BLACK);
				g.drawString(text, (float) (best[1] + 3), (float) (best[2] + bh - 3));
			}
		}
	}

	private static boolean near(final java.util.List<double[]> boxes, final double x, final double y, final double d) {
		for (final double[] b : boxes) if (Math.hypot(b[1] - x, b[2] - y) < d) return true;
		return false;
	}

	private boolean overlaps(final double x, final double y, final double w, final double h) {
		for (final double[] b : labels)
			if (x < b[1] + b[3] + 2 && b[1] < x + w + 2 && y < b[2] + b[4] + 2 && b[2] < y + h + 2) return true;
		return false;
	}

	/** The contour labels of the last render: {level, x, y, width, height} of each box (image pixels). */
	final java.util.List<double[]> labels = new java.util.ArrayList<>();

	/**
	 * Marching squares: one or two segments per grid cell where the level crosses its edges; returns the
	 * segments' midpoints in image pixels (where a label may go).
	 */
	private java.util.List<double[]> contour(final Graphics2D g, final Axes ax, final double level, final double cw,
		final double ch)
	{
		final java.util.List<double[]> mids = new java.util.ArrayList<>();
		for (int j = 0; j + 1 < n; j++) for (int i = 0; i + 1 < n; i++) {
			final double[] c = { values[j * n + i], values[j * n + i + 1], values[(j + 1) * n + i + 1], values[(j + 1) *
				n + i] };
			final double[][] corner = { { i, j }, { i + 1, j }, { i + 1, j + 1 }, { i, j + 1 } };
			final double[][] hits = new double[4][];
			int k = 0;
			for (int e = 0; e < 4; e++) {
				final double a = c[e], b = c[(e + 1) % 4];
				if (!(Double.isFinite(a) && Double.isFinite(b)) || (a < level) == (b < level)) continue;
				final double f = (level - a) / (b - a);
				final double[] p = corner[e], q = corner[(e + 1) % 4];
				hits[k++] = new double[] { (p[0] + f * (q[0] - p[0])) * cw, (p[1] + f * (q[1] - p[1])) * ch };
			}
			for (int h = 0; h + 1 < k; h += 2) {
				final double x0 = ax.px(hits[h][0]), y0 = ax.py(hits[h][1]), x1 = ax.px(hits[h + 1][0]), y1 = ax.py(
					hits[h + 1][1]);
				g.draw(new Line2D.Double(x0, y0, x1, y1));
				mids.add(new double[] { (x0 + x1) / 2, (y0 + y1) / 2 });
			}
		}
		return mids;
	}

	/** Every 4th grid line moved by the displacement, magnified so the largest spans 4% of the tile. */
	private double grid(final Graphics2D g, final Axes ax, final double cw, final double ch) {
		double longest = 0;
		for (int k = 0; k < du.length; k++) longest = Math.max(longest, Math.hypot(du[k], dv[k]));
		final double mag = longest > 0 ? 0.04 * Math.max(width, height) / longest : 0;
		g.setColor(new Color(0, 0, 0, 170));
		g.setStroke(new BasicStroke(1.2f));
		final int step = Math.max(1, (n - 1) / 10);
		for (int line = 0; line < n; line += step) for (int dir = 0; dir < 2; dir++) {
			final Path2D.Double p = new Path2D.Double();
			for (int t = 0; t < n; t++) {
				final int i = dir == 0 ? t : line, j = dir == 0 ? line : t, k = j * n + i;
				final double x = ax.px(i * cw + mag * du[k]), y = ax.py(j * ch + mag * dv[k]);
				if (t == 0) p.moveTo(x, y);
				else p.lineTo(x, y);
			}
			g.draw(p);
		}
		return mag;
	}

	private void colourBar(final Graphics2D g, final int x, final int y, final int h, final double lo, final double hi,
		final double[] levels)
	{
		for (int k = 0; k < h; k++) {
			g.setColor(HeatmapFigure.colour(1 - (double) k / Math.max(1, h - 1)));
			g.fillRect(x, y + k, 16, 1);
		}
		g.setColor(Color.BLACK);
		g.drawRect(x, y, 16, h);
		g.setFont(Axes.TICK);
		final double[] labels = levels.length > 0 ? levels : new double[] { lo, hi };
		for (final double v : labels) {
			final int yy = (int) Math.round(y + h - HeatmapFigure.fraction(v, lo, hi) * h);
			g.drawLine(x + 16, yy, x + 20, yy);
			g.drawString(Axes.format(v, labels), x + 23, yy + 4);
		}
		g.setFont(Axes.LABEL);
		g.drawString(unit, x - 4, y - 8);
	}

	/** A magnification as a short number: whole past 100, else 2 significant digits. */
	static String magnification(final double v) {
		return v >= 100 ? NumberText.fixed(v, 0) : NumberText.significant(v, 2);
	}
}
