package org.overlaplens.plot;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.geom.AffineTransform;
import java.util.ArrayList;
import java.util.List;

import org.overlaplens.util.NumberText;

/**
 * One plot panel: a data range mapped onto a pixel rectangle, with a frame, "nice" ticks, tick labels,
 * axis labels and a title drawn around it. Data y grows upwards unless {@link #yDown()} is set (image
 * coordinates, for plots over a tile).
 */
public final class Axes {

	public static final Font TITLE = new Font(Font.SANS_SERIF, Font.BOLD, 15);
	public static final Font LABEL = new Font(Font.SANS_SERIF, Font.PLAIN, 13);
	public static final Font TICK = new Font(Font.SANS_SERIF, Font.PLAIN, 11);

	/** Plot area in image pixels. */
	public final int left, top, width, height;
	private double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
	private boolean yDown;

	public Axes(final int left, final int top, final int width, final int height) {
		this.left = left;
		this.top = top;
		this.width = width;
		this.height = height;
	}

	/** Data range; empty or non-finite ranges are widened so that the mapping stays defined. */
	public Axes range(double xmin, double xmax, double ymin, double ymax) {
		if (!(Double.isFinite(xmin) && Double.isFinite(xmax))) {
			xmin = -1;
			xmax = 1;
		}
		if (!(Double.isFinite(ymin) && Double.isFinite(ymax))) {
			ymin = -1;
			ymax = 1;
		}
		if (!(xmax > xmin)) {
			xmin -= 0.5 + Math.abs(xmin) * 0.1;
			xmax = xmin + 1 + Math.abs(xmin) * 0.2;
		}
		if (!(ymax > ymin)) {
			ymin -= 0.5 + Math.abs(ymin) * 0.1;
			ymax = ymin + 1 + Math.abs(ymin) * 0.2;
		}
		x0 = xmin;
		x1 = xmax;
		y0 = ymin;
		y1 = ymax;
		return this;
	}

	/** Range of the values plus a fraction of padding on each side. */
	public Axes rangeOf(final double[] xs, final double[] ys, final double pad) {
		final double[] rx = extent(xs), ry = extent(ys);
		final double px = (rx[1] - rx[0]) * pad, py = (ry[1] - ry[0]) * pad;
		return range(rx[0] - px, rx[1] + px, ry[0] - py, ry[1] + py);
	}

	/** Data y grows downwards (image rows). */
	public Axes yDown() {
		yDown = true;
		return this;
	}

	public double px(final double x) {
		return left + (x - x0) / (x1 - x0) * width;
	}

	public double py(final double y) {
		final double f = (y - y0) / (y1 - y0);
		return yDown ? top + f * height : top + height - f * height;
	}

	/** Pixels per data unit along x. */
	public double scaleX() {
		return width / (x1 - x0);
	}

	/** Frame, ticks, labels and title; draw the data afterwards (clip to {@link #clip}). */
	public void draw(final Graphics2D g, final String title, final String xLabel, final String yLabel) {
		g.setColor(Color.WHITE);
		g.fillRect(left, top, width, height);
		g.setStroke(new BasicStroke(1f));
		g.setFont(TICK);
		final FontMetrics tm = g.getFontMetrics();
		final double[] xt = ticks(x0, x1, Math.max(3, width / 80)), yt = ticks(y0, y1, Math.max(3, height / 50));
		for (final double t : xt) {
			final int x = (int) Math.round(px(t));
			g.setColor(new Color(235, 235, 235));
			g.drawLine(x, top, x, top + height);
			g.setColor(Color.DARK_GRAY);
			g.drawLine(x, top + height, x, top + height + 4);
			final String s = format(t, xt);
			g.drawString(s, x - tm.stringWidth(s) / 2, top + height + 5 + tm.getAscent());
		}
		int widest = 0;
		for (final double t : yt) {
			final int y = (int) Math.round(py(t));
			g.setColor(new Color(235, 235, 235));
			g.drawLine(left, y, left + width, y);
			g.setColor(Color.DARK_GRAY);
			g.drawLine(left - 4, y, left, y);
			final String s = format(t, yt);
			widest = Math.max(widest, tm.stringWidth(s));
			g.drawString(s, left - 6 - tm.stringWidth(s), y + tm.getAscent() / 2 - 1);
		}
		g.setColor(Color.BLACK);
		g.drawRect(left, top, width, height);
		g.setFont(LABEL);
		final FontMetrics lm = g.getFontMetrics();
		if (xLabel != null) g.drawString(xLabel, left + (width - lm.stringWidth(xLabel)) / 2, top + height + 8 + tm
			.getHeight() + lm.getAscent());
		if (yLabel != null) {
			final AffineTransform saved = g.getTransform();
			g.translate(left - 12 - widest - lm.getDescent(), top + height / 2.0 + lm.stringWidth(yLabel) / 2.0);
			g.rotate(-Math.PI / 2);
			g.drawString(yLabel, 0, 0);
			g.setTransform(saved);
		}
		if (title != null) {
			g.setFont(TITLE);
			final FontMetrics fm = g.getFontMetrics();
			g.drawString(title, left + (width - fm.stringWidth(title)) / 2, top - 8);
		}
	}

	/** Restricts drawing to the plot area (call g.setClip(null) afterwards). */
	public void clip(final Graphics2D g) {
		g.setClip(left, top, width + 1, height + 1);
	}

	/** Tick positions at 1, 2 or 5 times a power of ten, about n of them inside [a, b]. */
	public static double[] ticks(final double a, final double b, final int n) {
		final double raw = (b - a) / Math.max(1, n);
		final double mag = Math.pow(10, Math.floor(Math.log10(raw)));
		final double f = raw / mag;
		final double step = (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * mag;
		final List<Double> t = new ArrayList<>();
		// ticks by index, k * step: adding step to v never ended where step is below the ulp of the range's
		// values (a range 1e16 .. 1e16 + 4); such ticks coincide and are kept once
		final double k0 = Math.ceil(a / step - 1e-9), k1 = Math.floor(b / step + 1e-9);
		if (!(k1 >= k0) || k1 - k0 > 4.0 * Math.max(1, n) + 10) return new double[0];
		for (int i = 0; i <= (int) (k1 - k0); i++) {
			final double k = k0 + i, v = k == 0 ? 0 : k * step;
			if (t.isEmpty() || v > t.get(t.size() - 1)) t.add(v);
		}
		final double[] out = new double[t.size()];
		for (int i = 0; i < out.length; i++) out[i] = t.get(i);
		return out;
	}

	/**
	 * A tick label with as many decimals as the tick step needs; a single value (a key's length) keeps its
	 * leading digit: 0.05 is "0.05", not "0" (the step is then the value's power of ten).
	 */
	public static String format(final double v, final double[] ticks) {
		final double step = ticks.length > 1 ? Math.abs(ticks[1] - ticks[0]) : v != 0 && Double.isFinite(v) ? Math.pow(
			10, Math.floor(Math.log10(Math.abs(v)))) : 1;
		// at most 17 decimals (all a double has): a step of 0 or below 1e-300 must not ask for 2^31 digits
		final int dec = (int) Math.max(0, Math.min(17, Math.ceil(-Math.log10(step) - 1e-9)));
		if (Math.abs(v) >= 1e5 || (v != 0 && Math.abs(v) < 1e-4)) return NumberText.scientific(v, 1);
		return NumberText.fixed(v, dec);
	}

	/** {min, max} of the finite values (NaN, NaN when there are none). */
	public static double[] extent(final double[] v) {
		double lo = Double.POSITIVE_INFINITY, hi = Double.NEGATIVE_INFINITY;
		for (final double d : v)
			if (Double.isFinite(d)) {
				lo = Math.min(lo, d);
				hi = Math.max(hi, d);
			}
		return lo <= hi ? new double[] { lo, hi } : new double[] { Double.NaN, Double.NaN };
	}
}
