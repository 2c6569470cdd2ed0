package org.overlaplens.plot;

import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;

import javax.imageio.ImageIO;


/** Figure canvases and PNG output (headless java.awt; written through {@link AtomicFiles}). */
public final class Png {

	private Png() {}

	/** A white RGB image. */
	public static BufferedImage canvas(final int width, final int height) {
		final BufferedImage img = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
		final Graphics2D g = img.createGraphics();
		g.setColor(Color.WHITE);
		g.fillRect(0, 0, width, height);
		g.dispose();
		return img;
	}

	/** Graphics with antialiased lines and text. */
	public static Graphics2D graphics(final BufferedImage img) {
		final Graphics2D g = img.createGraphics();
		g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
		g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
		g.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_NORMALIZE);
		return g;
	}

	/** The image as PNG bytes (for files, and for the report's embedded figures). */
	public static byte[] encode(final BufferedImage img) {
		final java.io.ByteArrayOutputStream bytes = new java.io.ByteArrayOutputStream();
		try {
			if (!ImageIO.write(img, "png", bytes)) throw new IllegalStateException("no PNG writer in this Java");
		}
		catch (final java.io.IOException e) {
			throw new IllegalStateException("cannot encode PNG in memory", e);
		}
		return bytes.toByteArray();
	}

	/** "Δ" + rest where the font can show it, "d" + rest otherwise. */
	public static String delta(final Font font, final String rest) {
		return (font.canDisplay('\u0394') ? "\u0394" : "d") + rest;
	}
}
