package org.overlaplens.plot;

import java.time.Duration;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Color;
import java.awt.image.BufferedImage;

import org.junit.jupiter.api.Test;

class AxesTest {

	@Test
	void ticksAreRoundNumbersInsideTheRange() {
		assertArrayEquals(new double[] { 0, 0.5, 1, 1.5, 2 }, Axes.ticks(-0.1, 2.2, 5), 1e-12);
		assertArrayEquals(new double[] { -20, -10, 0, 10, 20 }, Axes.ticks(-23, 27, 5), 1e-12);
		final double[] t = Axes.ticks(0.0012, 0.0068, 4);
		assertTrue(t.length >= 3 && t[0] >= 0.0012 && t[t.length - 1] <= 0.0068, java.util.Arrays.toString(t));
		assertEquals("0.002", Axes.format(0.002, t));
	}

	/** Issue 16: the arrow key was "0 px" for 0.05 px and "1 px" for 0.5 px (a lone value got 0 decimals). */
	@Test
	void aLoneValueKeepsItsLeadingDigit() {
		assertEquals("0.05", Axes.format(0.05, new double[] { 0.05 }));
		assertEquals("0.5", Axes.format(0.5, new double[] { 0.5 }));
		assertEquals("0.002", Axes.format(0.002, new double[] { 0.002 }));
		assertEquals("2", Axes.format(2, new double[] { 2 }));
		assertEquals("200", Axes.format(200, new double[] { 200 }));
		assertEquals("0", Axes.format(0, new double[] { 0 }));
	}

	@Test
	void mapsDataToPixelsBothWaysUp() {
		final Axes a = new Axes(100, 50, 200, 100).range(0, 10, 0, 5);
		assertEquals(100, a.px(0), 1e-12);
		assertEquals(300, a.px(10), 1e-12);
		assertEquals(150, a.py(0), 1e-12, "y grows upwards by default");
		assertEquals(50, a.py(5), 1e-12);
		assertEquals(50, a.yDown().py(0), 1e-12, "image coordinates on request");
		final Axes flat = new Axes(0, 0, 10, 10).range(3, 3, Double.NaN, 1);
		assertTrue(Double.isFinite(flat.px(3)) && Double.isFinite(flat.py(0)), "degenerate ranges stay defined");
	}

	@Test
	void drawsAFrameInsideItsRectangle() {
		final BufferedImage img = Png.canvas(400, 300);
		final Axes a = new Axes(80, 40, 280, 200).range(-1, 1, -1, 1);
		a.draw(Png.graphics(img), "title", "x", "y");
		assertEquals(Color.BLACK.getRGB(), img.getRGB(80, 140), "left edge of the frame");
		assertEquals(Color.WHITE.getRGB(), img.getRGB(5, 5));
	}

	@Test
	void ticksEndWhereTheStepIsBelowTheValuesUlp() {
		final double[] t = assertTimeoutPreemptively(Duration.ofSeconds(10), () -> Axes.ticks(1e16, 1e16 + 4, 5));
		assertTrue(t.length >= 1 && t.length <= 3, t.length + " ticks");
		for (int i = 0; i < t.length; i++) {
			assertTrue(t[i] >= 1e16 && t[i] <= 1e16 + 4);
			if (i > 0) assertTrue(t[i] > t[i - 1], "strictly increasing");
		}
		assertEquals(0, Axes.ticks(Double.NaN, 1, 5).length);
		assertArrayEquals(new double[] { 0 }, Axes.ticks(-Double.MAX_VALUE, Double.MAX_VALUE, 5), 0);
		assertArrayEquals(new double[] { 0, 1 }, Axes.ticks(-0.0, 1, 1), 0);
		// a step of 0 (equal ticks) asks for at most 17 decimals
		assertTrue(Axes.format(0.5, new double[] { 1, 1 }).length() <= 20, Axes.format(0.5, new double[] { 1, 1 }));
		assertTrue(Axes.format(0.5, new double[] { 0, Double.MIN_VALUE }).length() <= 20);
	}
}
