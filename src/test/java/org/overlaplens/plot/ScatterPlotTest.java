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

	/** Issue 16: residual against radius with the median and p95 per radius bin. */
	@Test
	void binnedQuantilesFollowTheTrendAndSkipThinBins() {
		final int n = 1000;
		final double[] x = new double[n], y = new double[n];
		for (int i = 0; i < n; i++) {
			x[i] = 10.0 * i / n;
			y[i] = x[i] + (i % 10) * 0.01; // a trend, 0.00 .. 0.09 of spread
		}
		final double[][] q = ScatterPlot.binnedQuantiles(x, y, 0, 10, 5);
		for (int b = 0; b < 5; b++) {
			assertEquals(2 * b + 1, q[b][0], 1e-12, "bin centre");
			assertEquals(2 * b + 1, q[b][1], 0.06, "median follows y = x");
			assertTrue(q[b][2] > q[b][1], "p95 above the median");
		}
		final double[][] thin = ScatterPlot.binnedQuantiles(new double[] { 1, 2, 3 }, new double[] { 1, 1, 1 }, 0, 4, 2);
		assertTrue(Double.isNaN(thin[0][1]) && Double.isNaN(thin[1][2]), "fewer than 5 points: no line");
		final BufferedImage with = new ScatterPlot("t", "x", "y").add("a", x, y).quantiles(5).render(400, 300),
			without = new ScatterPlot("t", "x", "y").add("a", x, y).render(400, 300);
		assertTrue(Pixels.count(with, new Color(31, 119, 180).darker(), 20) > Pixels.count(without, new Color(31, 119,
			180).darker(), 20) + 50, "the lines are drawn");
	}

	@Test
	void refusesSeriesOfDifferentLengths() {
		assertThrows(IllegalArgumentException.class, () -> new ScatterPlot("t", "x", "y").add("a", new double[2],
			new double[3]));
	}
}
