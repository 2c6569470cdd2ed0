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
}
