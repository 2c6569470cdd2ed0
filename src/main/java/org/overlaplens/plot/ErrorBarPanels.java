package org.overlaplens.plot;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.geom.Line2D;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;

/**
 * Panels stacked over one shared x axis (e.g. a layer's z), each showing one or more series of values with
 * +-1 standard error bars and an optional reference level (e.g. the pooled model's value, dashed). Points
 * marked are drawn in red (e.g. layers whose model differs from the rest); the legend says so.
 */
public final class ErrorBarPanels {

	private static final Color[] PALETTE = { new Color(31, 119, 180), new Color(44, 160, 44), new Color(148, 103,
		189) };
	private static final Color MARKED = new Color(214, 39, 40);

	private final String title, xLabel, markedLabel;
	private final double[] x;
	private final boolean[] marked;
	private final List<Panel> panels = new ArrayList<>();

	private static final class Panel {
		final String yLabel;
		final List<String> names = new ArrayList<>();
		final List<double[]> ys = new ArrayList<>(), errs = new ArrayList<>();
		final List<Double> refs = new ArrayList<>();

		Panel(final String yLabel) {
			this.yLabel = yLabel;
		}
	}

	/**
	 * @param marked per x, drawn in red (null: none)
	 * @param markedLabel the legend's word for the red points
	 */
	public ErrorBarPanels(final String title, final String xLabel, final double[] x, final boolean[] marked,
		final String markedLabel)
	{
		this.title = title;
		this.xLabel = xLabel;
		this.x = x.clone();
		this.marked = marked == null ? new boolean[x.length] : marked.clone();
		this.markedLabel = markedLabel;
	}

	/** A new panel below the others. */
	public ErrorBarPanels panel(final String yLabel) {
		panels.add(new Panel(yLabel));
		return this;
	}

	/** A series in the last panel: values, standard errors (NaN: no bar) and a reference level (NaN: none). */
	public ErrorBarPanels series(final String name, final double[] y, final double[] err, final double reference) {
		if (panels.isEmpty()) throw new IllegalStateException("no panel yet");
		if (y.length != x.length || err.length != x.length) throw new IllegalArgumentException("a series of " + y.length +
			" values for " + x.length + " x");
		final Panel p = panels.get(panels.size() - 1);
		p.names.add(name);
		p.ys.add(y.clone());
		p.errs.add(err.clone());
		p.refs.add(reference);
		return this;
	}

	public BufferedImage render(final int width, final int panelHeight) {
		final int top = 40, gap = 70;
		final int height = top + panels.size() * (panelHeight + gap) + 10;
		final BufferedImage img = Png.canvas(width, height);
		final Graphics2D g = Png.graphics(img);
		for (int k = 0; k < panels.size(); k++) {
			final Panel p = panels.get(k);
			final Axes ax = new Axes(90, top + k * (panelHeight + gap), width - 120, panelHeight);
			final List<Double> lo = new ArrayList<>(), hi = new ArrayList<>();
			for (int s = 0; s < p.ys.size(); s++) {
				for (int i = 0; i < x.length; i++) {
					final double e = Double.isFinite(p.errs.get(s)[i]) ? p.errs.get(s)[i] : 0;
					lo.add(p.ys.get(s)[i] - e);
					hi.add(p.ys.get(s)[i] + e);
				}
				lo.add(p.refs.get(s));
				hi.add(p.refs.get(s));
			}
			final double[] ys = new double[lo.size() + hi.size()];
			for (int i = 0; i < lo.size(); i++) {
				ys[i] = lo.get(i);
				ys[lo.size() + i] = hi.get(i);
			}
			final double[] rx = Axes.extent(x), ry = Axes.extent(ys);
			final double padX = Math.max(0.5, 0.05 * (rx[1] - rx[0])), padY = 0.08 * (ry[1] - ry[0]);
			ax.range(rx[0] - padX, rx[1] + padX, ry[0] - padY, ry[1] + padY);
			ax.draw(g, k == 0 ? title : null, k == panels.size() - 1 ? xLabel : null, p.yLabel);
			ax.clip(g);
			for (int s = 0; s < p.ys.size(); s++) {
				final Color c = PALETTE[s % PALETTE.length];
				final double ref = p.refs.get(s);
				if (Double.isFinite(ref)) {
					g.setColor(c);
					g.setStroke(new BasicStroke(1.2f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10, new float[] { 6, 4 },
						0));
					g.draw(new Line2D.Double(ax.left, ax.py(ref), ax.left + ax.width, ax.py(ref)));
				}
				g.setStroke(new BasicStroke(1.4f));
				final double[] y = p.ys.get(s), err = p.errs.get(s);
				for (int i = 0; i < x.length; i++) {
					if (!Double.isFinite(y[i])) continue;
					g.setColor(marked[i] ? MARKED : c);
					final double px = ax.px(x[i]), py = ax.py(y[i]);
					if (Double.isFinite(err[i]) && err[i] > 0) {
						final double a = ax.py(y[i] - err[i]), b = ax.py(y[i] + err[i]);
						g.draw(new Line2D.Double(px, a, px, b));
						g.draw(new Line2D.Double(px - 3, a, px + 3, a));
						g.draw(new Line2D.Double(px - 3, b, px + 3, b));
					}
					g.fill(new Rectangle2D.Double(px - 3, py - 3, 6, 6));
				}
			}
			g.setClip(null);
			g.setFont(Axes.LABEL);
			int ly = ax.top + 18;
			for (int s = 0; s < p.names.size(); s++, ly += 17) {
				g.setColor(PALETTE[s % PALETTE.length]);
				g.fillRect(ax.left + ax.width - 275, ly - 9, 8, 8);
				g.setColor(Color.BLACK);
				g.drawString(p.names.get(s) + (Double.isFinite(p.refs.get(s)) ? " (dashed: pooled)" : ""), ax.left +
					ax.width - 261, ly);
			}
			boolean any = false;
			for (final boolean m : marked) any |= m;
			if (any && markedLabel != null) {
				g.setColor(MARKED);
				g.fillRect(ax.left + ax.width - 275, ly - 9, 8, 8);
				g.setColor(Color.BLACK);
				g.drawString(markedLabel, ax.left + ax.width - 261, ly);
			}
		}
		g.dispose();
		return img;
	}
}
