package org.overlaplens.plot;

import java.awt.Color;
import java.awt.image.BufferedImage;

/** Test helper: counts pixels close to a colour. */
final class Pixels {

	private Pixels() {}

	static int count(final BufferedImage img, final Color c, final int tol) {
		int n = 0;
		for (int y = 0; y < img.getHeight(); y++)
			for (int x = 0; x < img.getWidth(); x++) {
				final int p = img.getRGB(x, y);
				if (Math.abs(((p >> 16) & 255) - c.getRed()) <= tol && Math.abs(((p >> 8) & 255) - c.getGreen()) <= tol &&
					Math.abs((p & 255) - c.getBlue()) <= tol) n++;
			}
		return n;
	}

	static int countIn(final BufferedImage img, final Color c, final int tol, final int x0, final int y0,
		final int x1, final int y1)
	{
		return count(img.getSubimage(x0, y0, x1 - x0, y1 - y0), c, tol);
	}

	/** Pixels in [x0, x1) x [y0, y1) with a colour (channels apart by more than 30): not white, grey or black. */
	static int chromatic(final BufferedImage img, final int x0, final int y0, final int x1, final int y1) {
		int n = 0;
		for (int y = y0; y < y1; y++)
			for (int x = x0; x < x1; x++) {
				final int p = img.getRGB(x, y), r = (p >> 16) & 255, g = (p >> 8) & 255, b = p & 255;
				if (Math.max(r, Math.max(g, b)) - Math.min(r, Math.min(g, b)) > 30) n++;
			}
		return n;
	}

	/** The columns [first, last] in row band [y0, y1) holding a chromatic pixel, or null. */
	static int[] chromaticColumns(final BufferedImage img, final int x0, final int y0, final int x1, final int y1) {
		int first = -1, last = -1;
		for (int x = x0; x < x1; x++)
			if (chromatic(img, x, y0, x + 1, y1) > 0) {
				if (first < 0) first = x;
				last = x;
			}
		return first < 0 ? null : new int[] { first, last };
	}
}
