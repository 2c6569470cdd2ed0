package org.overlaplens.fit;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;

import org.overlaplens.match.PointMatch;
import org.overlaplens.model.LensModel;

/**
 * Synthetic correspondences from a known model (no images): specimen points sampled uniformly in the
 * pairwise overlaps of tiles placed by translation, mapped through the inverse correction into each
 * tile's raw pixels, plus Gaussian localisation noise and a fraction of gross outliers (a displacement
 * of 5-40 px, as a wrong match inside a matching window would be).
 */
public final class SyntheticMatches {

	public final List<String> ids = new ArrayList<>();
	public final Map<String, double[]> offsets = new LinkedHashMap<>();
	public final Map<String, int[]> sizes = new LinkedHashMap<>();
	public final int width, height;

	public SyntheticMatches(final int width, final int height) {
		this.width = width;
		this.height = height;
	}

	/** The report's Table 1 geometry (12288 px tiles) scaled to tiles of the given width. */
	public static SyntheticMatches report(final int width) {
		final double s = width / 12288.0;
		final SyntheticMatches m = new SyntheticMatches(width, width);
		m.tile("T0", 0, 0);
		m.tile("T1", 11081.8 * s, -10.1 * s);
		m.tile("T2", 90.4 * s, 11012.2 * s);
		m.tile("T3", 11027.6 * s, 11019.8 * s);
		return m;
	}

	/** A cols x rows grid with the given overlap fraction. */
	public static SyntheticMatches grid(final int width, final int cols, final int rows, final double overlap) {
		final SyntheticMatches m = new SyntheticMatches(width, width);
		for (int r = 0; r < rows; r++) for (int c = 0; c < cols; c++)
			m.tile("t" + r + c, c * width * (1 - overlap) + 1.3 * r, r * width * (1 - overlap) - 0.7 * c);
		return m;
	}

	public SyntheticMatches tile(final String id, final double x, final double y) {
		ids.add(id);
		offsets.put(id, new double[] { x, y });
		sizes.put(id, new int[] { width, height });
		return this;
	}

	/** Offsets perturbed by up to +-error px (the fixed first tile unchanged), seeded. */
	public Map<String, double[]> perturbedOffsets(final double error, final long seed) {
		final SplittableRandom rnd = new SplittableRandom(seed);
		final Map<String, double[]> out = new LinkedHashMap<>();
		for (final String id : ids) {
			final double[] o = offsets.get(id).clone();
			if (!id.equals(ids.get(0))) {
				o[0] += error * (2 * rnd.nextDouble() - 1);
				o[1] += error * (2 * rnd.nextDouble() - 1);
			}
			out.put(id, o);
		}
		return out;
	}

	/**
	 * About density matches per million px^2 of each pairwise overlap.
	 */
	public List<PointMatch> matches(final LensModel truth, final double density, final double noise,
		final double outliers, final long seed)
	{
		final SplittableRandom rnd = new SplittableRandom(seed);
		final List<PointMatch> out = new ArrayList<>();
		final double[] pa = new double[2], pb = new double[2];
		for (int a = 0; a < ids.size(); a++) for (int b = a + 1; b < ids.size(); b++) {
			final double[] oa = offsets.get(ids.get(a)), ob = offsets.get(ids.get(b));
			final double x0 = Math.max(oa[0], ob[0]), x1 = Math.min(oa[0], ob[0]) + width;
			final double y0 = Math.max(oa[1], ob[1]), y1 = Math.min(oa[1], ob[1]) + height;
			if (x1 <= x0 || y1 <= y0) continue;
			final int n = (int) Math.round(density * (x1 - x0) * (y1 - y0) / 1e6);
			for (int k = 0; k < n; k++) {
				final double gx = x0 + (x1 - x0) * rnd.nextDouble(), gy = y0 + (y1 - y0) * rnd.nextDouble();
				truth.inverse(gx - oa[0], gy - oa[1], pa);
				truth.inverse(gx - ob[0], gy - ob[1], pb);
				if (!inside(pa) || !inside(pb)) continue;
				double xb = pb[0] + noise * gauss(rnd), yb = pb[1] + noise * gauss(rnd);
				if (rnd.nextDouble() < outliers) {
					final double len = 5 + 35 * rnd.nextDouble(), ang = 2 * Math.PI * rnd.nextDouble();
					xb += len * Math.cos(ang);
					yb += len * Math.sin(ang);
				}
				out.add(new PointMatch(ids.get(a), pa[0] + noise * gauss(rnd), pa[1] + noise * gauss(rnd), ids.get(b),
					xb, yb));
			}
		}
		return out;
	}

	private boolean inside(final double[] p) {
		return p[0] >= 0 && p[1] >= 0 && p[0] < width && p[1] < height;
	}

	static double gauss(final SplittableRandom rnd) {
		// Box-Muller, seeded
		final double u = 1 - rnd.nextDouble(), v = rnd.nextDouble();
		return Math.sqrt(-2 * Math.log(u)) * Math.cos(2 * Math.PI * v);
	}
}
