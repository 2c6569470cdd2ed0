package org.overlaplens.match;

/**
 * An axis-aligned rectangle [x0, x1) x [y0, y1) in some tile's pixel frame. Immutable.
 */
public final class Rect {

	public final double x0, y0, x1, y1;

	public Rect(final double x0, final double y0, final double x1, final double y1) {
		this.x0 = x0;
		this.y0 = y0;
		this.x1 = x1;
		this.y1 = y1;
	}

	public double width() {
		return Math.max(0, x1 - x0);
	}

	public double height() {
		return Math.max(0, y1 - y0);
	}

	public double area() {
		return width() * height();
	}

	public boolean isEmpty() {
		return !(x1 > x0 && y1 > y0);
	}

	public boolean contains(final double x, final double y) {
		return x >= x0 && x < x1 && y >= y0 && y < y1;
	}

	/** This rectangle grown by m on every side. */
	public Rect grow(final double m) {
		return new Rect(x0 - m, y0 - m, x1 + m, y1 + m);
	}

	public Rect intersect(final Rect o) {
		return new Rect(Math.max(x0, o.x0), Math.max(y0, o.y0), Math.min(x1, o.x1), Math.min(y1, o.y1));
	}

	/** True when o lies inside this rectangle. */
	public boolean covers(final Rect o) {
		return o.x0 >= x0 && o.y0 >= y0 && o.x1 <= x1 && o.y1 <= y1;
	}

	/** Integer pixel bounds {x, y, w, h} covering this rectangle (floor/ceil), e.g. for an image ROI. */
	public int[] pixelBounds() {
		final int x = (int) Math.floor(x0), y = (int) Math.floor(y0);
		return new int[] { x, y, (int) Math.ceil(x1) - x, (int) Math.ceil(y1) - y };
	}

	@Override
	public boolean equals(final Object o) {
		if (!(o instanceof Rect)) return false;
		final Rect r = (Rect) o;
		return x0 == r.x0 && y0 == r.y0 && x1 == r.x1 && y1 == r.y1;
	}

	@Override
	public int hashCode() {
		return Double.hashCode(x0) * 31 * 31 * 31 + Double.hashCode(y0) * 31 * 31 + Double.hashCode(x1) * 31 +
			Double.hashCode(y1);
	}

	@Override
	public String toString() {
		return "[" + x0 + "," + x1 + ") x [" + y0 + "," + y1 + ")";
	}
}
