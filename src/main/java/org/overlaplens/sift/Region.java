package org.overlaplens.sift;

/** An axis-aligned rectangle of whole pixels: columns x..x+width-1, rows y..y+height-1. */
public final class Region {

	public final int x, y, width, height;

	public Region(final int x, final int y, final int width, final int height) {
		if (width <= 0 || height <= 0) throw new IllegalArgumentException("empty region " + width + " x " + height);
		this.x = x;
		this.y = y;
		this.width = width;
		this.height = height;
	}

	public static Region whole(final PixelSource source) {
		return new Region(0, 0, source.width(), source.height());
	}

	/** Whether the pixel whose centre is nearest to (px, py) lies in this region. */
	public boolean containsPoint(final double px, final double py) {
		final double cx = Math.floor(px + 0.5), cy = Math.floor(py + 0.5);
		return cx >= x && cx < x + width && cy >= y && cy < y + height;
	}

	public boolean insideImage(final int imageWidth, final int imageHeight) {
		return x >= 0 && y >= 0 && (long) x + width <= imageWidth && (long) y + height <= imageHeight;
	}

	@Override
	public String toString() {
		return x + "," + y + "," + width + "," + height;
	}
}
