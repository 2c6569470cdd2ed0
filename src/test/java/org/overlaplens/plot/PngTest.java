package org.overlaplens.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.awt.Color;
import java.awt.Font;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class PngTest {

	@Test
	void writesAReadablePngAndNoTemporaryFile(@TempDir final Path dir) throws Exception {
		final BufferedImage img = Png.canvas(30, 20);
		img.setRGB(3, 4, Color.RED.getRGB());
		final Path f = dir.resolve("a.png");
		Png.write(f, img);
		final BufferedImage back = ImageIO.read(f.toFile());
		assertEquals(30, back.getWidth());
		assertEquals(Color.RED.getRGB(), back.getRGB(3, 4));
		assertEquals(Color.WHITE.getRGB(), back.getRGB(0, 0));
		try (java.util.stream.Stream<Path> s = Files.list(dir)) {
			assertEquals(1, s.count());
		}
	}

	@Test
	void deltaFallsBackToPlainLetters() {
		final String s = Png.delta(new Font(Font.SANS_SERIF, Font.PLAIN, 12), "x");
		assertEquals(true, s.equals("\u0394x") || s.equals("dx"));
	}
}
