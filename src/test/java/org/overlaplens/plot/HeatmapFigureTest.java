package org.overlaplens.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;

import java.awt.Color;
import java.awt.image.BufferedImage;
import java.nio.file.Path;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class HeatmapFigureTest {

	@Test
	void drawsPanelsWithTheMarkedCell(@TempDir final Path dir) throws Exception {
		final double[] xs = { -10, -5, 0, 5, 10 }, ys = { -5, 0, 5 };
		final double[][][] v = new double[4][3][5];
		for (int p = 0; p < 4; p++) for (int i = 0; i < 3; i++) for (int j = 0; j < 5; j++) v[p][i][j] = p + i * j;
		final BufferedImage img = HeatmapFigure.draw("test", new String[] { "a", "b", "c", "d" }, v, xs, ys,
			new int[] { 2, 1 });
		final Path f = dir.resolve("h.png");
		java.nio.file.Files.write(f, Png.encode(img));
		final BufferedImage back = ImageIO.read(f.toFile());
		assertEquals(img.getWidth(), back.getWidth());
		// colour ramp ends differ and the mark is red
		assertNotEquals(HeatmapFigure.colour(0), HeatmapFigure.colour(1));
		boolean red = false;
		for (int y = 0; y < back.getHeight() && !red; y++) for (int x = 0; x < back.getWidth(); x++)
			if (back.getRGB(x, y) == Color.RED.getRGB()) {
				red = true;
				break;
			}
		assertEquals(true, red);
	}

	/** Issue 16: sweep cells that ran off are grey and do not stretch the colour scale of the others. */
	@Test
	void greyedCellsAreGreyAndLeftOutOfTheColourRange() {
		final double[] xs = { -10, -5, 0, 5, 10 }, ys = { -5, 0, 5 };
		final double[][][] v = new double[1][3][5];
		for (int i = 0; i < 3; i++) for (int j = 0; j < 5; j++) v[0][i][j] = i * j;
		v[0][2][4] = 1e6; // the cell that ran off
		final boolean[][] off = new boolean[3][5];
		off[2][4] = true;
		final BufferedImage img = HeatmapFigure.draw("t", new String[] { "a" }, v, xs, ys, null, off);
		// panel 0 from (46, 54), 22 px cells, dy = 5 (iy 2) in the top row; a point off the cross's diagonals
		assertEquals(new Color(215, 215, 215).getRGB(), img.getRGB(46 + 4 * 22 + 11, 54 + 4));
		assertEquals(HeatmapFigure.colour(1).getRGB(), img.getRGB(46 + 3 * 22 + 11, 54 + 4), "the highest cell left");
	}

	@Test
	void colourFractionsStayDefinedOverTheWholeDoubleRange() {
		assertEquals(1.0, HeatmapFigure.fraction(1e308, -1e308, 1e308));
		assertEquals(0.5, HeatmapFigure.fraction(0, -1e308, 1e308));
		assertEquals(0.0, HeatmapFigure.fraction(-1e308, -1e308, 1e308));
		assertEquals(HeatmapFigure.colour(0), HeatmapFigure.colour(Double.NaN));
		assertEquals(HeatmapFigure.colour(0), HeatmapFigure.colour(-0.0));
		assertEquals(HeatmapFigure.colour(1), HeatmapFigure.colour(Math.nextUp(1.0)));
		assertEquals(HeatmapFigure.colour(1), HeatmapFigure.colour(Double.POSITIVE_INFINITY));
		assertNotEquals(HeatmapFigure.colour(1), HeatmapFigure.colour(Math.nextDown(0.75)));
	}
}
