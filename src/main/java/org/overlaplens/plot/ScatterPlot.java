package org.overlaplens.plot;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Ellipse2D;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * A scatter plot of one or more point series with a legend, e.g. residual against radius from the
 * distortion centre (before and after the correction). Large series are drawn with small translucent dots.
 */
public final class ScatterPlot {

	private static final Color[] PALETTE = { new Color(31, 119, 180), new Color(255, 127, 14), new Color(44, 160,
		44), new Color(214, 39, 40), new Color(148, 103, 189) };

	private final String title, xLabel, yLabel;
	private final List<double[]> xs = new ArrayList<>(), ys = new ArrayList<>();
	private final List<String> names = new ArrayList<>();
	private double[] range;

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
		g.setClip(null);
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

	public void write(final Path file, final int width, final int height) {
		Png.write(file, render(width, height));
	}
}
