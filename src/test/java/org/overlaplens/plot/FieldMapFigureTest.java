package org.overlaplens.plot;

import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Color;
import java.awt.image.BufferedImage;

import org.junit.jupiter.api.Test;

class FieldMapFigureTest {

	/** r^2 from the tile middle on an n x n grid over a w x w tile. */
	private static double[] radial(final int n, final int w) {
		final double[] v = new double[n * n];
		for (int j = 0; j < n; j++) for (int i = 0; i < n; i++) {
			final double x = (w - 1.0) * i / (n - 1) - (w - 1) / 2.0, y = (w - 1.0) * j / (n - 1) - (w - 1) / 2.0;
			v[j * n + i] = (x * x + y * y) / 1e4;
		}
		return v;
	}

	@Test
	void colourGrowsWithTheValueAndContoursAreDrawn() {
		final int n = 21, w = 1000;
		final BufferedImage img = new FieldMapFigure("r^2", "px", w, w, n, radial(n, w)).render(760, 680);
		// square tile: plot area min(560, 570) = 560 px from (80, 40)
		final Color corner = new Color(img.getRGB(84, 44)), middle = new Color(img.getRGB(80 + 280 + 7, 40 + 280 + 7));
		final Color top = HeatmapFigure.colour(1), bottom = HeatmapFigure.colour(0);
		assertTrue(distance(corner, top) < distance(corner, bottom), "corner is the high end: " + corner);
		assertTrue(distance(middle, bottom) < distance(middle, top), "middle is the low end: " + middle);
		// contour lines are near-white, translucent: the ramp has no such colour
		int light = 0;
		for (int y = 40; y < 600; y++) for (int x = 80; x < 640; x++) {
			final Color c = new Color(img.getRGB(x, y));
			if (c.getRed() > 200 && c.getGreen() > 200 && c.getBlue() > 200) light++;
		}
		assertTrue(light > 500, light + " contour pixels");
	}

	/** Every contour line carries its value, inside the map, and no two labels overlap. */
	@Test
	void contoursAreLabelledWithTheirValues() {
		final int n = 21, w = 1000;
		final FieldMapFigure f = new FieldMapFigure("r^2", "px", w, w, n, radial(n, w));
		f.render(760, 680);
		// levels 0, 20, ..., 100 of a 0..100 map: 0 is the minimum, the others cross it
		assertTrue(f.labels.size() >= 4, f.labels.size() + " labels");
		for (int a = 0; a < f.labels.size(); a++) {
			final double[] p = f.labels.get(a);
			assertTrue(p[1] >= 80 && p[1] + p[3] <= 80 + 560 && p[2] >= 40 && p[2] + p[4] <= 40 + 560, "inside the map");
			for (int b = 0; b < a; b++) {
				final double[] q = f.labels.get(b);
				assertTrue(p[1] + p[3] <= q[1] || q[1] + q[3] <= p[1] || p[2] + p[4] <= q[2] || q[2] + q[4] <= p[2],
					"labels " + a + " and " + b + " overlap");
			}
		}
	}

	@Test
	void theDistortedGridIsDrawnOverTheMap() {
		final int n = 21, w = 1000;
		final double[] v = radial(n, w), du = new double[n * n], dv = new double[n * n];
		for (int k = 0; k < du.length; k++) du[k] = 0.01 * v[k];
		final BufferedImage plain = new FieldMapFigure("m", "px", w, w, n, v).render(760, 680),
			grid = new FieldMapFigure("m", "px", w, w, n, v).distortedGrid(du, dv).render(760, 680);
		int dark = 0, darkPlain = 0;
		for (int y = 40; y < 600; y++) for (int x = 80; x < 640; x++) {
			if (grey(grid.getRGB(x, y)) < 60) dark++;
			if (grey(plain.getRGB(x, y)) < 60) darkPlain++;
		}
		assertTrue(dark > darkPlain + 2000, dark + " vs " + darkPlain + " dark pixels");
	}

	@Test
	void refusesValuesOfTheWrongSize() {
		assertThrows(IllegalArgumentException.class, () -> new FieldMapFigure("m", "px", 10, 10, 3, new double[8]));
		assertThrows(IllegalArgumentException.class, () -> new FieldMapFigure("m", "px", 10, 10, 3, new double[9])
			.distortedGrid(new double[9], new double[8]));
	}

	private static int grey(final int rgb) {
		return Math.max((rgb >> 16) & 255, Math.max((rgb >> 8) & 255, rgb & 255));
	}

	private static double distance(final Color a, final Color b) {
		return Math.abs(a.getRed() - b.getRed()) + Math.abs(a.getGreen() - b.getGreen()) + Math.abs(a.getBlue() - b
			.getBlue());
	}
}
