package org.overlaplens.sift;

/**
 * A SIFT keypoint with its descriptor. Coordinates are in the source image's pixels (the centre of
 * pixel (0,0) is (0,0)); the descriptor holds 128 bytes in OpenCV's units (0..255, read unsigned),
 * so that the report's L2 threshold t = 200 means what it meant there.
 */
public final class Feature {

	public final double x, y, scale, orientation;
	public final byte[] descriptor;

	public Feature(final double x, final double y, final double scale, final double orientation,
		final byte[] descriptor)
	{
		this.x = x;
		this.y = y;
		this.scale = scale;
		this.orientation = orientation;
		this.descriptor = descriptor;
	}

	/** Squared L2 distance between two descriptors, in OpenCV units squared. */
	public static int distanceSquared(final byte[] a, final byte[] b) {
		int sum = 0;
		for (int i = 0; i < a.length; i++) {
			final int d = (a[i] & 0xff) - (b[i] & 0xff);
			sum += d * d;
		}
		return sum;
	}

	public double distance(final Feature other) {
		return Math.sqrt(distanceSquared(descriptor, other.descriptor));
	}
}
