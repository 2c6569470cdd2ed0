package org.overlaplens.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Color;
import java.awt.image.BufferedImage;

import org.junit.jupiter.api.Test;

class ScatterPlotTest {

	@Test
	void drawsEverySeriesInItsColourWhereTheDataAre() {
		final int n = 500;
		final double[] r = new double[n], before = new double[n], after = new double[n];
		for (int i = 0; i < n; i++) {
			r[i] = i * 17.0;
			before[i] = 1e-8 * r[i] * r[i];
			after[i] = 0.02;
		}
		final BufferedImage img = ScatterPlot.residualVsRadius("residual vs radius").add("before", r, before).add(
			"after", r, after).render(640, 420);
		assertEquals(640, img.getWidth());
		final Color blue = new Color(31, 119, 180), orange = new Color(255, 127, 14);
		assertTrue(Pixels.count(img, blue, 40) > 300 && Pixels.count(img, orange, 40) > 300);
		// "after" is flat and low: apart from its legend entry, its dots lie in the bottom fifth of the plot area
		// (80, 40, 530 x 320)
		final int all = Pixels.count(img, orange, 40), bottom = Pixels.countIn(img, orange, 40, 80, 40 + 256, 610, 360);
		assertTrue(bottom > 0.8 * all, bottom + " of " + all);
	}

	@Test
	void refusesSeriesOfDifferentLengths() {
		assertThrows(IllegalArgumentException.class, () -> new ScatterPlot("t", "x", "y").add("a", new double[2],
			new double[3]));
	}
}
