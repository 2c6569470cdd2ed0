package org.overlaplens.sift;

import java.util.ArrayList;
import java.util.List;

/**
 * The report's matching rule, for tests: a feature of A matches the nearest-descriptor feature of B
 * whose position lies within a window around A's position mapped by a known transform, if that
 * descriptor distance is below a threshold. Test support, not a test.
 */
final class WindowMatcher {

	interface Map {
		double[] apply(double x, double y);
	}

	private WindowMatcher() {}

	/** Pairs {index in a, index in b}. */
	static List<int[]> match(final List<Feature> a, final List<Feature> b, final Map map, final double window,
		final double maxDistance)
	{
		final List<int[]> out = new ArrayList<>();
		final int max2 = (int) Math.floor(maxDistance * maxDistance);
		for (int i = 0; i < a.size(); i++) {
			final Feature fa = a.get(i);
			final double[] p = map.apply(fa.x, fa.y);
			int best = -1, bestD = Integer.MAX_VALUE;
			for (int j = 0; j < b.size(); j++) {
				final Feature fb = b.get(j);
				if (Math.abs(fb.x - p[0]) > window || Math.abs(fb.y - p[1]) > window) continue;
				final int d = Feature.distanceSquared(fa.descriptor, fb.descriptor);
				if (d < bestD) {
					bestD = d;
					best = j;
				}
			}
			if (best >= 0 && bestD < max2) out.add(new int[] { i, best });
		}
		return out;
	}

	/** Per pair, the position error of b against a mapped: {ex, ey}. */
	static double[][] errors(final List<Feature> a, final List<Feature> b, final List<int[]> pairs, final Map map) {
		final double[][] e = new double[pairs.size()][];
		for (int k = 0; k < e.length; k++) {
			final Feature fa = a.get(pairs.get(k)[0]), fb = b.get(pairs.get(k)[1]);
			final double[] p = map.apply(fa.x, fa.y);
			e[k] = new double[] { fb.x - p[0], fb.y - p[1] };
		}
		return e;
	}
}
