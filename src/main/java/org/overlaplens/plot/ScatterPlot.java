package org.overlaplens.plot;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Path2D;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;

import org.overlaplens.fit.ResidualStats;
import org.overlaplens.util.Bins;

/**
 * A scatter plot of one or more point series with a legend, e.g. residual against radius from the
 * distortion centre (before and after the correction). Large series are drawn with small translucent dots;
 * with {@link #quantiles(int)} each series also gets its median (solid) and 95th percentile (dashed) per
 * x bin, so a trend shows through the cloud.
 */
public final class ScatterPlot {

	private static final Color[] PALETTE = { new Color(31, 119, 180), new Color(255, 127, 14), new Color(44, 160,
		44), new Color(214, 39, 40), new Color(148, 103, 189) };

	private final String title, xLabel, yLabel;
	private final List<double[]> xs = new ArrayList<>(), ys = new ArrayList<>();
	private final List<String> names = new ArrayList<>();
	private double[] range;
	private int bins;

	public ScatterPlot(final String title, final String xLabel, final String yLabel) {
		this.title = title;
		this.xLabel = xLabel;
		this.yLabel = yLabel;
	}

	/** Adds a series (arrays are not copied; do not change them before rendering). */
	public ScatterPlot add(final String name, final double[] x, final double[] y) {
		if (x.length != y.length) throw new IllegalArgumentException("x and y differ in length");
		names.add(name);
		xs.add(x);
		ys.add(y);
		return this;
	}

	/** Fixed data range instead of the series' extent. */
	public ScatterPlot range(final double xmin, final double xmax, final double ymin, final double ymax) {
		range = new double[] { xmin, xmax, ymin, ymax };
		return this;
	}

	/** Median and p95 lines per series over this many equal x bins (0: none; bins with under 5 points skipped). */
	public ScatterPlot quantiles(final int bins) {
		this.bins = Math.max(0, bins);
		return this;
	}

	/** Residual (px) against radius from the distortion centre (px), one series per name. */
	public static ScatterPlot residualVsRadius(final String title) {
		return new ScatterPlot(title, "radius from the centre (px)", "residual (px)");
	}

	public BufferedImage render(final int width, final int height) {
		final BufferedImage img = Png.canvas(width, height);
		final Graphics2D g = Png.graphics(img);
		final Axes ax = new Axes(80, 40, width - 110, height - 100);
		if (range != null) ax.range(range[0], range[1], range[2], range[3]);
		else {
			int n = 0;
			for (final double[] x : xs) n += x.length;
			final double[] allX = new double[n], allY = new double[n];
			int k = 0;
			for (int s = 0; s < xs.size(); s++)
				for (int i = 0; i < xs.get(s).length; i++, k++) {
					allX[k] = xs.get(s)[i];
					allY[k] = ys.get(s)[i];
				}
			ax.rangeOf(allX, allY, 0.04);
		}
		ax.draw(g, title, xLabel, yLabel);
		ax.clip(g);
		for (int s = 0; s < xs.size(); s++) {
			final int n = xs.get(s).length;
			final double r = n > 2000 ? 1.8 : 2.6;
			final Color c = PALETTE[s % PALETTE.length];
			g.setColor(new Color(c.getRed(), c.getGreen(), c.getBlue(), n > 2000 ? 90 : 200));
			final double[] x = xs.get(s), y = ys.get(s);
			if (n > 20000) {
				// 10^5 antialiased discs cost a second; a 2 px square per point looks the same at this size
				final Object aa = g.getRenderingHint(RenderingHints.KEY_ANTIALIASING);
				g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_OFF);
				for (int i = 0; i < n; i++)
					if (Double.isFinite(x[i]) && Double.isFinite(y[i])) g.fillRect((int) Math.floor(ax.px(x[i]) - 0.5),
						(int) Math.floor(ax.py(y[i]) - 0.5), 2, 2);
				g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, aa);
			}
			else for (int i = 0; i < n; i++)
				if (Double.isFinite(x[i]) && Double.isFinite(y[i])) g.fill(new Ellipse2D.Double(ax.px(x[i]) - r, ax.py(
					y[i]) - r, 2 * r, 2 * r));
		}
		if (bins > 0) for (int s = 0; s < xs.size(); s++) quantileLines(g, ax, xs.get(s), ys.get(s), PALETTE[s %
			PALETTE.length].darker());
		g.setClip(null);
		if (bins > 0) {
			g.setFont(Axes.TICK);
			g.setColor(Color.DARK_GRAY);
			g.drawString("lines per radius bin: median (solid), 95th percentile (dashed)", ax.left + 8, ax.top + 16);
		}
		if (names.size() > 1 || (names.size() == 1 && names.get(0) != null)) {
			g.setFont(Axes.LABEL);
			int y = ax.top + 20;
			for (int s = 0; s < names.size(); s++) {
				if (names.get(s) == null) continue;
				g.setColor(PALETTE[s % PALETTE.length]);
				g.fillOval(ax.left + ax.width - 170, y - 9, 10, 10);
				g.setColor(Color.BLACK);
				g.drawString(names.get(s), ax.left + ax.width - 154, y);
				y += 18;
			}
		}
		g.dispose();
		return img;
	}

	/** Per bin of x over the axes' range: {bin centre, median, p95} of y, NaN where under 5 points. */
	static double[][] binnedQuantiles(final double[] x, final double[] y, final double lo, final double hi,
		final int bins)
	{
		final List<List<Double>> in = new ArrayList<>();
		for (int b = 0; b < bins; b++) in.add(new ArrayList<>());
		for (int i = 0; i < x.length; i++) {
			if (!(Double.isFinite(x[i]) && Double.isFinite(y[i]))) continue;
			final int b = Bins.index(x[i] - lo, hi - lo, bins);
			if (b >= 0) in.get(b).add(y[i]);
		}
		final double[][] out = new double[bins][];
		for (int b = 0; b < bins; b++) {
			final double c = lo + (b + 0.5) * (hi - lo) / bins;
			final List<Double> v = in.get(b);
			if (v.size() < 5) {
				out[b] = new double[] { c, Double.NaN, Double.NaN };
				continue;
			}
			final double[] a = new double[v.size()];
			for (int i = 0; i < a.length; i++) a[i] = v.get(i);
			final ResidualStats st = new ResidualStats(a);
			out[b] = new double[] { c, st.median, st.p95 };
		}
		return out;
	}

	private void quantileLines(final Graphics2D g, final Axes ax, final double[] x, final double[] y, final Color c) {
		final double[] ex = Axes.extent(x);
		if (!(ex[1] > ex[0])) return;
		final double[][] q = binnedQuantiles(x, y, ex[0], Math.nextUp(ex[1]), bins);
		g.setColor(c);
		for (int k = 1; k <= 2; k++) {
			g.setStroke(k == 1 ? new BasicStroke(2.2f) : new BasicStroke(2.2f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_ROUND,
				1f, new float[] { 7f, 5f }, 0f));
			final Path2D.Double p = new Path2D.Double();
			boolean open = false;
			for (final double[] b : q) {
				if (!Double.isFinite(b[k])) {
					open = false;
					continue;
				}
				if (open) p.lineTo(ax.px(b[0]), ax.py(b[k]));
				else p.moveTo(ax.px(b[0]), ax.py(b[k]));
				open = true;
			}
			g.draw(p);
		}
		g.setStroke(new BasicStroke(1f));
	}
}
