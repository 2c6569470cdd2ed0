package org.overlaplens.util;

/**
 * Equal bins over [0, extent): bin k is [k * extent / count, (k + 1) * extent / count), the bounds the
 * analysis tables and figures report. The index agrees with those bounds for every double: a value a hair
 * below a bound (Math.nextDown) is in the bin below it, a value on a bound in the bin above, -0 in bin 0,
 * and NaN, infinities and values outside [0, extent) in none. (floor(v / (extent / count)) does not: the
 * division rounds, so it could put nextDown(extent) in bin count or a value just below a bound above it.)
 */
public final class Bins {

	private Bins() {}

	/** The lower bound of bin k (k = count gives extent itself). */
	public static double lower(final int k, final double extent, final int count) {
		return k * extent / count;
	}

	/** The bin of v, or -1 when v is not in [0, extent) (NaN included) or there are no bins. */
	public static int index(final double v, final double extent, final int count) {
		if (count < 1 || !(v >= 0 && v < extent)) return -1;
		int k = (int) Math.min(count - 1, Math.floor(v / extent * count));
		while (k > 0 && v < lower(k, extent, count))
			k--;
		while (k < count - 1 && v >= lower(k + 1, extent, count))
			k++;
		return k;
	}
}
