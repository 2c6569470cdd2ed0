package org.overlaplens.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.awt.Color;
import java.awt.Font;
import java.awt.image.BufferedImage;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.Test;

class PngTest {

	@Test
	void encodesAReadablePng() throws Exception {
		final BufferedImage img = Png.canvas(30, 20);
		img.setRGB(3, 4, Color.RED.getRGB());
		final BufferedImage back = ImageIO.read(new java.io.ByteArrayInputStream(Png.encode(img)));
		assertEquals(30, back.getWidth());
		assertEquals(Color.RED.getRGB(), back.getRGB(3, 4));
		assertEquals(Color.WHITE.getRGB(), back.getRGB(0, 0));
	}

	@Test
	void deltaFallsBackToPlainLetters() {
		final String s = Png.delta(new Font(Font.SANS_SERIF, Font.PLAIN, 12), "x");
		assertEquals(true, s.equals("\u0394x") || s.equals("dx"));
	}
}
