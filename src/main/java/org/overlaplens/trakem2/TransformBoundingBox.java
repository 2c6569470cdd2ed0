package org.overlaplens.trakem2;

import org.overlaplens.model.PointMap;

/**
 * The bounding box TrakEM2 gives a patch with a coordinate transform: the box of the transformed
 * vertices of its TransformMesh (rows of vertices alternating with half-offset rows), with
 * box.x = (int) xMin, box.y = (int) yMin (truncation, not floor) and the size ceil(max - min).
 * See docs/trakem2.md.
 */
public final class TransformBoundingBox {

	public final int x, y, width, height;

	public TransformBoundingBox(final int x, final int y, final int width, final int height) {
		this.x = x;
		this.y = y;
		this.width = width;
		this.height = height;
	}

	/** Box of ct over the mesh of a w x h source image with mesh resolution mres. */
	public static TransformBoundingBox of(final PointMap ct, final int w, final int h, final int mres) {
		final int numXs = Math.max(2, mres);
		final double dxR = (double) w / (numXs - 1);
		final double dyR = 2 * Math.sqrt(0.75 * dxR * dxR);
		final int numYs = Math.max(2, (int) (h / dyR + 0.5) + 1);
		final double dx = (w - 1.0) / (numXs - 1), dy = (h - 1.0) / (numYs - 1);
		final double[] mm = { Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY,
			Double.NEGATIVE_INFINITY };
		final double[] o = new double[2];
		for (int yi = 0; yi < numYs; yi++) {
			final double yf = yi * dy;
			for (int k = 0; k < numXs; k++) {
				ct.apply(k * dx, yf, o);
				extend(mm, o);
			}
			if (yi > 0) {
				final double yh = yf - dy / 2;
				for (int k = 0; k < numXs - 1; k++) {
					ct.apply((k + 0.5) * dx, yh, o);
					extend(mm, o);
				}
			}
		}
		if (!(Double.isFinite(mm[0]) && Double.isFinite(mm[1]) && Double.isFinite(mm[2]) && Double.isFinite(mm[3])))
			throw new IllegalArgumentException("the transform is not finite over the tile");
		return new TransformBoundingBox((int) mm[0], (int) mm[1], (int) Math.ceil(mm[2] - mm[0]),
			(int) Math.ceil(mm[3] - mm[1]));
	}

	private static void extend(final double[] mm, final double[] p) {
		// Math.min/max propagate NaN, which the caller then rejects
		mm[0] = Math.min(mm[0], p[0]);
		mm[1] = Math.min(mm[1], p[1]);
		mm[2] = Math.max(mm[2], p[0]);
		mm[3] = Math.max(mm[3], p[1]);
	}

	@Override
	public String toString() {
		return "(" + x + ", " + y + ", " + width + ", " + height + ")";
	}
}
