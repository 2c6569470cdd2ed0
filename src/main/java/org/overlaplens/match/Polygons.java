package org.overlaplens.match;

import java.util.ArrayList;
import java.util.List;

/** Convex polygon helpers for {@link OverlapFinder} (vertices as {x, y} arrays). */
final class Polygons {

	private Polygons() {}

	static double signedArea(final double[][] p) {
		double s = 0;
		for (int i = 0; i < p.length; i++) {
			final double[] a = p[i], b = p[(i + 1) % p.length];
			s += a[0] * b[1] - b[0] * a[1];
		}
		return 0.5 * s;
	}

	/** The polygon with positive orientation (reversed if it was clockwise in y-down terms). */
	static double[][] positive(final double[][] p) {
		if (signedArea(p) >= 0) return p;
		final double[][] r = new double[p.length][];
		for (int i = 0; i < p.length; i++) r[i] = p[p.length - 1 - i];
		return r;
	}

	/**
	 * Sutherland-Hodgman: the part of {@code subject} inside the convex {@code clip}; both must have
	 * positive orientation. Returns an empty array when they do not overlap.
	 */
	static double[][] clip(final double[][] subject, final double[][] clip) {
		List<double[]> out = new ArrayList<>();
		for (final double[] v : subject) out.add(v);
		for (int e = 0; e < clip.length && !out.isEmpty(); e++) {
			final double[] a = clip[e], b = clip[(e + 1) % clip.length];
			final List<double[]> in = out;
			out = new ArrayList<>();
			for (int i = 0; i < in.size(); i++) {
				final double[] p = in.get(i), q = in.get((i + 1) % in.size());
				final double sp = side(a, b, p), sq = side(a, b, q);
				if (sp >= 0) out.add(p);
				if ((sp >= 0) != (sq >= 0)) {
					final double t = sp / (sp - sq);
					out.add(new double[] { p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]) });
				}
			}
		}
		return out.toArray(new double[0][]);
	}

	/** Positive when p lies to the left of a->b (inside for a positively oriented polygon). */
	private static double side(final double[] a, final double[] b, final double[] p) {
		return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
	}
}
