package org.overlaplens.sift;

import java.util.ArrayList;
import java.util.List;
import org.overlaplens.util.Parallel;

/**
 * Lowe's keypoint detection in one octave: local extrema of the DoG over 3 x 3 x 3 neighbours, refined
 * by a quadratic fit (up to 5 moves to a neighbouring sample), dropped at low contrast or on edges
 * (principal curvature ratio above r). Thresholds follow OpenCV on [0,1] intensities.
 */
final class ExtremaDetector {

	/** Keypoints closer than this to the octave's border are not searched (OpenCV: 5). */
	static final int BORDER = 5;
	static final int MAX_MOVES = 5;

	private ExtremaDetector() {}

	static List<Keypoint> detect(final Octave o, final SiftParameters p, final Parallel par) {
		final int w = o.width, h = o.height;
		final List<Keypoint> all = new ArrayList<>();
		if (w <= 2 * BORDER || h <= 2 * BORDER) return all;
		final float prelim = (float) (0.5 * p.contrastThreshold / p.steps);
		for (int s = 1; s <= p.steps; s++) {
			final int layer = s;
			final List<List<Keypoint>> bands = par.map(h - 2 * BORDER, 32, (from, to) -> {
				final List<Keypoint> out = new ArrayList<>();
				scan(o, layer, BORDER + from, BORDER + to, prelim, p, out);
				return out;
			});
			for (final List<Keypoint> b : bands)
				all.addAll(b);
		}
		return all;
	}

	private static void scan(final Octave o, final int s, final int y0, final int y1, final float prelim,
		final SiftParameters p, final List<Keypoint> out)
	{
		final int w = o.width;
		final float[] prev = o.dog[s - 1], cur = o.dog[s], next = o.dog[s + 1];
		final float[] left = new float[w], right = new float[w], hiH = new float[w], loH = new float[w];
		for (int y = y0; y < y1; y++) {
			final int row = y * w;
			// Left/right neighbours' max and min first (same-index loops), so the pixel loop tests one
			// combined condition: most pixels of EM images pass the contrast pre-threshold, about one in
			// ten is a horizontal extremum, and separate branches mispredict (about 20% faster).
			System.arraycopy(cur, row, left, 1, w - 1);
			System.arraycopy(cur, row + 1, right, 0, w - 1);
			neighbourBounds(left, right, hiH, loH, w);
			for (int x = BORDER, i = row + BORDER; x < w - BORDER; x++, i++) {
				final float v = cur[i];
				if ((v > prelim) & (v >= hiH[x])) {
					if (isMax(v, cur, i, w) && isMax(v, prev, i, w) && isMax(v, next, i, w)) {
						final Keypoint k = refine(o, x, y, s, p);
						if (k != null) out.add(k);
					}
				}
				else if ((v < -prelim) & (v <= loH[x])) {
					if (isMin(v, cur, i, w) && isMin(v, prev, i, w) && isMin(v, next, i, w)) {
						final Keypoint k = refine(o, x, y, s, p);
						if (k != null) out.add(k);
					}
				}
			}
		}
	}

	private static void neighbourBounds(final float[] left, final float[] right, final float[] hi, final float[] lo,
		final int n)
	{
		for (int x = 0; x < n; x++) {
			hi[x] = Math.max(left[x], right[x]);
			lo[x] = Math.min(left[x], right[x]);
		}
	}

	/** v >= the 3 x 3 neighbourhood centred on i in layer a (the centre itself included). */
	private static boolean isMax(final float v, final float[] a, final int i, final int w) {
		final int u = i - w, d = i + w;
		return v >= a[u - 1] && v >= a[u] && v >= a[u + 1] && v >= a[d - 1] && v >= a[d] && v >= a[d + 1] &&
			v >= a[i - 1] && v >= a[i] && v >= a[i + 1];
	}

	private static boolean isMin(final float v, final float[] a, final int i, final int w) {
		final int u = i - w, d = i + w;
		return v <= a[u - 1] && v <= a[u] && v <= a[u + 1] && v <= a[d - 1] && v <= a[d] && v <= a[d + 1] &&
			v <= a[i - 1] && v <= a[i] && v <= a[i + 1];
	}

	/** Quadratic refinement of OpenCV's adjustLocalExtrema; null when rejected. */
	static Keypoint refine(final Octave o, int x, int y, int s, final SiftParameters p) {
		final int w = o.width, h = o.height, steps = p.steps;
		double ox = 0, oy = 0, os = 0;
		double dx = 0, dy = 0, ds = 0, dxx = 0, dyy = 0, dxy = 0;
		float v = 0;
		int move = 0;
		for (; move < MAX_MOVES; move++) {
			final float[] prev = o.dog[s - 1], cur = o.dog[s], next = o.dog[s + 1];
			final int i = y * w + x;
			v = cur[i];
			dx = 0.5 * (cur[i + 1] - cur[i - 1]);
			dy = 0.5 * (cur[i + w] - cur[i - w]);
			ds = 0.5 * (next[i] - prev[i]);
			dxx = cur[i + 1] + cur[i - 1] - 2.0 * v;
			dyy = cur[i + w] + cur[i - w] - 2.0 * v;
			final double dss = next[i] + prev[i] - 2.0 * v;
			dxy = 0.25 * (cur[i + w + 1] - cur[i + w - 1] - cur[i - w + 1] + cur[i - w - 1]);
			final double dxs = 0.25 * (next[i + 1] - next[i - 1] - prev[i + 1] + prev[i - 1]);
			final double dys = 0.25 * (next[i + w] - next[i - w] - prev[i + w] + prev[i - w]);
			// Solve H * off = -grad by Cramer's rule (H symmetric 3 x 3).
			final double c00 = dyy * dss - dys * dys, c01 = dxs * dys - dxy * dss, c02 = dxy * dys - dxs * dyy;
			final double det = dxx * c00 + dxy * c01 + dxs * c02;
			if (det == 0 || !Double.isFinite(det)) return null;
			final double c11 = dxx * dss - dxs * dxs, c12 = dxy * dxs - dxx * dys, c22 = dxx * dyy - dxy * dxy;
			ox = -(c00 * dx + c01 * dy + c02 * ds) / det;
			oy = -(c01 * dx + c11 * dy + c12 * ds) / det;
			os = -(c02 * dx + c12 * dy + c22 * ds) / det;
			if (Math.abs(ox) < 0.5 && Math.abs(oy) < 0.5 && Math.abs(os) < 0.5) break;
			if (Math.abs(ox) > 1e6 || Math.abs(oy) > 1e6 || Math.abs(os) > 1e6) return null;
			x += (int) Math.round(ox);
			y += (int) Math.round(oy);
			s += (int) Math.round(os);
			if (s < 1 || s > steps || x < ExtremaDetector.BORDER || x >= w - BORDER || y < BORDER || y >= h - BORDER)
				return null;
		}
		if (move >= MAX_MOVES) return null;
		final double contrast = v + 0.5 * (dx * ox + dy * oy + ds * os);
		if (Math.abs(contrast) * steps < p.contrastThreshold) return null;
		final double tr = dxx + dyy, det2 = dxx * dyy - dxy * dxy;
		final double r = p.edgeThreshold;
		if (det2 <= 0 || tr * tr * r >= (r + 1) * (r + 1) * det2) return null;
		final double sigma = p.initialSigma * Math.pow(2, (s + os) / steps);
		// the sub-pixel position in the whole octave: the same bits whether this octave is a chunk or not
		final int gx = x + o.originX, gy = y + o.originY;
		return new Keypoint(x, y, s, gx + ox, gy + oy, sigma);
	}
}
