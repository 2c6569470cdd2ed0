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
		final Color blue = new Color(31, 119, 180);
		final int plot = 700 - 110; // square tile: the plot area is 590 px wide, from (80, 40)
		final int corner = Pixels.countIn(img, blue, 60, 80, 40, 80 + plot / 4, 40 + plot / 4);
		final int centre = Pixels.countIn(img, blue, 60, 80 + 3 * plot / 8, 40 + 3 * plot / 8, 80 + 5 * plot / 8, 40 +
			5 * plot / 8);
		assertTrue(corner > 2 * centre, corner + " corner vs " + centre + " centre pixels");
	}

	@Test
	void unbinnedVectorsDrawToo() {
		final BufferedImage img = radialField().cells(0).render(500, 500);
		assertTrue(Pixels.count(img, new Color(31, 119, 180), 60) > 1000);
	}

	@Test
	void aVectorAHairInsideTheTileCornerIsDrawnAndANaNPositionIsLeftOut() {
		final Color blue = new Color(31, 119, 180);
		final double w = 2048, h = 1536;
		final double[] one = { -40 }; // pointing into the plot, which clips
		final BufferedImage corner = new QuiverPlot("corner", w, h, new double[] { Math.nextDown(w) }, new double[] { Math
			.nextDown(h) }, one, one).cells(24).render(500, 400);
		assertTrue(Pixels.count(corner, blue, 60) > 10, "the corner vector's arrow");
		// a NaN position used to land in cell 0 and turn that cell's mean (and its arrow) into NaN
		final BufferedImage nan = new QuiverPlot("nan", w, h, new double[] { 10, Double.NaN }, new double[] { 10, 10 },
			new double[] { 40, 40 }, new double[] { 40, 40 }).cells(24).render(500, 400);
		final BufferedImage alone = new QuiverPlot("alone", w, h, new double[] { 10 }, new double[] { 10 }, new double[] {
			40 }, new double[] { 40 }).cells(24).render(500, 400);
		assertTrue(Pixels.count(alone, blue, 60) > 10);
		assertEquals(Pixels.count(alone, blue, 60), Pixels.count(nan, blue, 60), "the NaN position is left out");
	}
}
