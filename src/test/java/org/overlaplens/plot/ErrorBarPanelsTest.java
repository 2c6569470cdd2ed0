package org.overlaplens.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;

import org.junit.jupiter.api.Test;

class ErrorBarPanelsTest {

	private static int count(final BufferedImage img, final int rgb) {
		int n = 0;
		for (int y = 0; y < img.getHeight(); y++) for (int x = 0; x < img.getWidth(); x++)
			if ((img.getRGB(x, y) & 0xffffff) == rgb) n++;
		return n;
	}

	@Test
	void stacksPanelsAndDrawsTheMarkedPointsInRed() {
		final double[] z = { 0, 1, 2, 3 };
		final ErrorBarPanels p = new ErrorBarPanels("t", "z", z, new boolean[] { false, false, true, false }, "differs")
			.panel("a").series("a", new double[] { 1, 1.1, 3, 0.9 }, new double[] { 0.1, 0.1, 0.1, Double.NaN }, 1.2)
			.panel("b").series("b1", z, z, Double.NaN).series("b2", z, z, 0);
		final BufferedImage img = p.render(600, 200);
		assertEquals(600, img.getWidth());
		assertEquals(40 + 2 * (200 + 70) + 10, img.getHeight(), "two panels");
		final int red = 214 << 16 | 39 << 8 | 40;
		assertTrue(count(img, red) > 30, "the marked point (and its legend) in red");
		final BufferedImage none = new ErrorBarPanels("t", "z", z, null, "differs").panel("a").series("a", z, z, 1)
			.render(600, 200);
		assertEquals(0, count(none, red), "nothing marked, nothing red");
	}

	@Test
	void refusesSeriesOfAnotherLength() {
		final ErrorBarPanels p = new ErrorBarPanels("t", "z", new double[] { 0, 1 }, null, null);
		assertThrows(IllegalStateException.class, () -> p.series("a", new double[2], new double[2], 0));
		p.panel("a");
		assertThrows(IllegalArgumentException.class, () -> p.series("a", new double[3], new double[3], 0));
	}
}
