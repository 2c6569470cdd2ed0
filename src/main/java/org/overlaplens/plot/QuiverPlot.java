package org.overlaplens.plot;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;
import java.util.Locale;

import org.overlaplens.util.Bins;
import org.overlaplens.util.NumberText;

/**
 * Residual vectors over a tile (image coordinates, y down): an arrow from each position in the direction
 * of its residual, magnified so that the 95th percentile spans about a tenth of the tile, coloured by its length
 * (colour bar on the right), with a key arrow. Many vectors are averaged on a grid first ({@link
 * #render(int, int)} with cells &gt; 0) so the field stays readable. Plots to be compared (before and after a
 * correction) share one magnification and colour scale through {@link #scale(double)}.
 */
public final class QuiverPlot {

	private final String title;
	private final double tileWidth, tileHeight;
	private final double[] x, y, u, v;
	private int cells = 24;
	private double reference = Double.NaN;

	/** Positions (x, y) in tile pixels and residuals (u, v) in px; arrays are not copied. */
	public QuiverPlot(final String title, final double tileWidth, final double tileHeight, final double[] x,
		final double[] y, final double[] u, final double[] v)
	{
		if (y.length != x.length || u.length != x.length || v.length != x.length)
			throw new IllegalArgumentException("arrays of different lengths");
		this.title = title;
		this.tileWidth = tileWidth;
		this.tileHeight = tileHeight;
		this.x = x;
		this.y = y;
		this.u = u;
		this.v = v;
	}

	/** Average the vectors in cells x cells bins over the tile (0: draw every vector). Default 24. */
	public QuiverPlot cells(final int n) {
		cells = Math.max(0, n);
		return this;
	}

	/**
	 * The arrow length (px) that spans a tenth of the tile and tops the colour bar, instead of this plot's own
	 * {@link #typical()}: give two plots the same value to draw them on one magnification.
	 */
	public QuiverPlot scale(final double longestPx) {
		reference = longestPx;
		return this;
	}

	/** The longest arrow this plot draws (after the grid averaging), px: what {@link #scale} takes. */
	public double longest() {
		final double[][] a = arrows();
		double longest = 0;
		for (int i = 0; i < a[2].length; i++)
			if (Double.isFinite(a[2][i]) && Double.isFinite(a[3][i])) longest = Math.max(longest, Math.hypot(a[2][i],
				a[3][i]));
		return longest;
	}

	/**
	 * The 95th percentile of the arrows' lengths (px): the default scale, so that one outlier does not shrink
	 * the field to dots (longer arrows are drawn longer, in the colour bar's top colour).
	 */
	public double typical() {
		final double[][] a = arrows();
		final double[] len = new double[a[2].length];
		int n = 0;
		for (int i = 0; i < len.length; i++)
			if (Double.isFinite(a[2][i]) && Double.isFinite(a[3][i])) len[n++] = Math.hypot(a[2][i], a[3][i]);
		if (n == 0) return 0;
		final double[] v = java.util.Arrays.copyOf(len, n);
		java.util.Arrays.sort(v);
		return v[(int) Math.ceil(0.95 * (n - 1))];
	}

	/** {x, y, u, v} of the arrows drawn: the vectors, or their means per grid cell. */
	private double[][] arrows() {
		double[] px = x, py = y, pu = u, pv = v;
		if (cells > 0) {
			final int nb = cells * cells;
			final double[] sx = new double[nb], sy = new double[nb], su = new double[nb], sv = new double[nb];
			final int[] n = new int[nb];
			for (int i = 0; i < x.length; i++) {
				if (!(Double.isFinite(u[i]) && Double.isFinite(v[i]))) continue;
				// exact bins: floor(x / w * cells) put x = nextDown(w) in bin cells and dropped it, a NaN x in bin 0
				final int c = Bins.index(x[i], tileWidth, cells), r = Bins.index(y[i], tileHeight, cells);
				if (c < 0 || r < 0) continue;
				final int b = r * cells + c;
				sx[b] += x[i];
				sy[b] += y[i];
				su[b] += u[i];
				sv[b] += v[i];
				n[b]++;
			}
			int m = 0;
			for (final int k : n)
				if (k > 0) m++;
			px = new double[m];
			py = new double[m];
			pu = new double[m];
			pv = new double[m];
			int j = 0;
			for (int b = 0; b < nb; b++)
				if (n[b] > 0) {
					px[j] = sx[b] / n[b];
					py[j] = sy[b] / n[b];
					pu[j] = su[b] / n[b];
					pv[j] = sv[b] / n[b];
					j++;
				}
		}
		return new double[][] { px, py, pu, pv };
	}

	public BufferedImage render(final int width, final int height) {
		final double[][] a = arrows();
		final double[] px = a[0], py = a[1], pu = a[2], pv = a[3];
		final double own = longest();
		final double typical = typical();
		final double longest = reference > 0 && Double.isFinite(reference) ? reference : typical;
		final BufferedImage img = Png.canvas(width, height);
		final Graphics2D g = Png.graphics(img);
		// keep the tile's aspect ratio inside the plot area; the colour bar on the right
		final int availW = width - 190, availH = height - 110;
		final double s = Math.min(availW / tileWidth, availH / tileHeight);
		final int pw = (int) Math.round(tileWidth * s), ph = (int) Math.round(tileHeight * s);
		final Axes ax = new Axes(80, 40, pw, ph).range(0, tileWidth, 0, tileHeight).yDown();
		ax.draw(g, title, "x (px)", "y (px)");
		// magnification: the scale's arrow (95th percentile) spans a tenth of the tile; the key has a round length
		final double unit = longest > 0 ? nice(longest / 2) : 1;
		final double mag = longest > 0 ? 0.1 * Math.max(tileWidth, tileHeight) / longest : 1;
		ax.clip(g);
		g.setStroke(new BasicStroke(1.4f));
		for (int i = 0; i < px.length; i++)
			if (Double.isFinite(pu[i]) && Double.isFinite(pv[i])) {
				g.setColor(colour(longest > 0 ? Math.min(1, Math.hypot(pu[i], pv[i]) / longest) : 0));
				arrow(g, ax.px(px[i]), ax.py(py[i]), ax.px(px[i] + mag * pu[i]), ax.py(py[i] + mag * pv[i]));
			}
		g.setClip(null);
		colourBar(g, ax.left + pw + 20, ax.top, ph, longest > 0 ? longest : 1);
		final double ax0 = ax.left + 10, ay0 = ax.top + ph + 58;
		g.setColor(Color.BLACK);
		arrow(g, ax0, ay0, ax0 + mag * unit * s, ay0);
		g.setFont(Axes.LABEL);
		final String key = String.format(Locale.ROOT, "%s px (arrows magnified %sx); longest %s px, 95%% up to %s px",
			Axes.format(unit, new double[] { unit }), FieldMapFigure.magnification(mag), NumberText.significant(own, 2),
			NumberText.significant(typical, 2));
		g.drawString(key, (float) (ax0 + mag * unit * s + 10), (float) ay0 + 5);
		g.dispose();
		return img;
	}

	/** The arrows' colour for a length fraction f of the longest: the heatmaps' ramp short of its pale yellow. */
	static Color colour(final double f) {
		return HeatmapFigure.colour(0.85 * f);
	}

	/** Arrow length 0 .. top (px), in the arrows' colours. */
	private static void colourBar(final Graphics2D g, final int x, final int y, final int h, final double top) {
		for (int k = 0; k < h; k++) {
			g.setColor(colour(1 - (double) k / Math.max(1, h - 1)));
			g.fillRect(x, y + k, 16, 1);
		}
		g.setColor(Color.BLACK);
		g.drawRect(x, y, 16, h);
		g.setFont(Axes.TICK);
		final double[] t = Axes.ticks(0, top, 5);
		for (final double v : t) {
			final int yy = (int) Math.round(y + h - v / top * h);
			g.drawLine(x + 16, yy, x + 20, yy);
			g.drawString(Axes.format(v, t), x + 23, yy + 4);
		}
		g.setFont(Axes.LABEL);
		g.drawString("length (px)", x - 10, y - 8);
		g.setFont(Axes.TICK);
		// a row below the x axis' tick labels, whose last one sits right under the bar's left side
		g.drawString("longer: top colour", x - 30, y + h + 34);
	}

	private static void arrow(final Graphics2D g, final double x0, final double y0, final double x1, final double y1) {
		g.draw(new Line2D.Double(x0, y0, x1, y1));
		final double len = Math.hypot(x1 - x0, y1 - y0);
		if (len < 2) return;
		final double head = Math.min(7, len * 0.35), ang = Math.atan2(y1 - y0, x1 - x0);
		final Path2D.Double h = new Path2D.Double();
		h.moveTo(x1, y1);
		h.lineTo(x1 - head * Math.cos(ang - 0.4), y1 - head * Math.sin(ang - 0.4));
		h.lineTo(x1 - head * Math.cos(ang + 0.4), y1 - head * Math.sin(ang + 0.4));
		h.closePath();
		g.fill(h);
	}

	/** 1, 2 or 5 times a power of ten, not above v. */
	private static double nice(final double v) {
		final double mag = Math.pow(10, Math.floor(Math.log10(v)));
		final double f = v / mag;
		return (f >= 5 ? 5 : f >= 2 ? 2 : 1) * mag;
	}
}
