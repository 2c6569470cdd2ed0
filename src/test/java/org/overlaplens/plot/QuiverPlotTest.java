package org.overlaplens.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Color;
import java.awt.image.BufferedImage;

import org.junit.jupiter.api.Test;
import org.overlaplens.model.RadialDivisionModel;

class QuiverPlotTest {

	/** The residual field of a radial model: arrows point outwards, longest at the corners. */
	private static QuiverPlot radialField() {
		final RadialDivisionModel m = RadialDivisionModel.exact(2048, 2048, 2e-11 * 36, 1024, 1024);
		final int n = 4000;
		final double[] x = new double[n], y = new double[n], u = new double[n], v = new double[n];
		final double[] d = new double[2];
		for (int i = 0; i < n; i++) {
			x[i] = (i * 7919 % 2048) + 0.5;
			y[i] = (i * 104729 % 2048) + 0.5;
			m.inverse(x[i], y[i], d);
			u[i] = d[0] - x[i];
			v[i] = d[1] - y[i];
		}
		return new QuiverPlot("distortion of a radial model", 2048, 2048, x, y, u, v);
	}

	@Test
	void arrowsAreLongestAtTheCornersAndLeaveTheCentreAlmostEmpty() {
		final BufferedImage img = radialField().cells(16).render(700, 700);
		final int plot = 700 - 190; // square tile: the plot area is 510 px wide, from (80, 40); the colour bar right
		final int corner = Pixels.chromatic(img, 80, 40, 80 + plot / 4, 40 + plot / 4);
		final int centre = Pixels.chromatic(img, 80 + 3 * plot / 8, 40 + 3 * plot / 8, 80 + 5 * plot / 8, 40 + 5 * plot /
			8);
		assertTrue(corner > 2 * centre, corner + " corner vs " + centre + " centre pixels");
	}

	/** "longer: top colour" keeps off the row of the x axis' tick labels, where the last tick sits under the bar. */
	@Test
	void theColourBarsNoteLeavesTheTickRowFree() {
		final BufferedImage img = radialField().cells(16).render(760, 680);
		// plot 570 x 570 px from (80, 40); the bar at x = 670; tick labels of the x axis in rows 616..627
		int dark = 0;
		for (int y = 616; y <= 627; y++) for (int x = 666; x < 760; x++) {
			final Color c = new Color(img.getRGB(x, y));
			if (c.getRed() + c.getGreen() + c.getBlue() < 300) dark++;
		}
		assertEquals(0, dark, "nothing but ticks in the tick row right of the plot");
	}

	@Test
	void unbinnedVectorsDrawToo() {
		final BufferedImage img = radialField().cells(0).render(500, 500);
		assertTrue(Pixels.chromatic(img, 80, 40, 80 + 310, 40 + 310) > 1000);
	}

	@Test
	void aVectorAHairInsideTheTileCornerIsDrawnAndANaNPositionIsLeftOut() {
		final double w = 2048, h = 1536;
		final double[] one = { -40 }; // pointing into the plot, which clips
		final BufferedImage corner = new QuiverPlot("corner", w, h, new double[] { Math.nextDown(w) }, new double[] { Math
			.nextDown(h) }, one, one).cells(24).render(500, 400);
		assertTrue(plotArea(corner) > 10, "the corner vector's arrow");
		// a NaN position used to land in cell 0 and turn that cell's mean (and its arrow) into NaN
		final BufferedImage nan = new QuiverPlot("nan", w, h, new double[] { 10, Double.NaN }, new double[] { 10, 10 },
			new double[] { 40, 40 }, new double[] { 40, 40 }).cells(24).render(500, 400);
		final BufferedImage alone = new QuiverPlot("alone", w, h, new double[] { 10 }, new double[] { 10 }, new double[] {
			40 }, new double[] { 40 }).cells(24).render(500, 400);
		assertTrue(plotArea(alone) > 10);
		assertEquals(plotArea(alone), plotArea(nan), "the NaN position is left out");
	}

	/** Issue 16: before and after on one magnification, so "after" looks as small as it is. */
	@Test
	void plotsOnOneScaleDrawATenTimesShorterVectorTenTimesShorter() {
		final QuiverPlot big = one(1.0), small = one(0.1);
		assertEquals(1.0, big.longest(), 1e-12);
		final int[] b = arrowColumns(big.render(700, 700)), own = arrowColumns(small.render(700, 700)),
			shared = arrowColumns(small.scale(big.longest()).render(700, 700));
		final int lb = b[1] - b[0], lown = own[1] - own[0], lshared = shared[1] - shared[0];
		// alone, each plot blows its longest arrow up to a tenth of the tile: the two look the same
		assertEquals(lb, lown, 2, "own magnification");
		assertEquals(lb / 10.0, lshared, 3, "one magnification: a tenth of the length (" + lb + " px vs " + lshared + ")");
	}

	/** Arrows are coloured by length: a short one darker (low end of the ramp) than the longest. */
	@Test
	void arrowsAreColouredByLength() {
		final Color shortest = QuiverPlot.colour(0.05), longest = QuiverPlot.colour(1);
		assertTrue(shortest.getGreen() < longest.getGreen() - 100, shortest + " vs " + longest);
		final BufferedImage img = new QuiverPlot("two", 1000, 1000, new double[] { 200, 700 }, new double[] { 500, 500 },
			new double[] { 5, 100 }, new double[] { 0, 0 }).cells(0).render(700, 700);
		// the long arrow's shaft at x 700 -> 800 px in data (plot pixels 80 + 0.51 * x), row of y = 500
		final int y = 40 + (int) Math.round(0.51 * 500), x = 80 + (int) Math.round(0.51 * 750);
		final Color c = new Color(img.getRGB(x, y));
		assertTrue(Math.abs(c.getGreen() - longest.getGreen()) < 40, "long arrow colour " + c + " vs " + longest);
	}

	/** One vector of length len (px) along +x in the middle of a 1000 px tile. */
	private static QuiverPlot one(final double len) {
		return new QuiverPlot("one", 1000, 1000, new double[] { 500 }, new double[] { 500 }, new double[] { len },
			new double[] { 0 }).cells(0);
	}

	/** The arrow's first and last column in the plot area's middle rows (700 x 700: area 510 px from (80, 40)). */
	private static int[] arrowColumns(final BufferedImage img) {
		final int mid = 40 + 255;
		return Pixels.chromaticColumns(img, 82, mid - 8, 80 + 508, mid + 8);
	}

	/** Coloured pixels inside the plot area of a 500 x 400 render of a 2048 x 1536 tile (310 x 232 px). */
	private static int plotArea(final BufferedImage img) {
		return Pixels.chromatic(img, 80, 40, 80 + 311, 40 + 233);
	}
}
