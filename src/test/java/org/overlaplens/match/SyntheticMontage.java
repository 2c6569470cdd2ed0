package org.overlaplens.match;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.SplittableRandom;

import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.sift.Feature;

/**
 * Test data: features of the report's 2x2 block (Table 1 offsets scaled to the tile size), seen through
 * a known division model. Specimen points are sampled in world space where at least two tiles overlap
 * (plus a margin), mapped into each tile by the model's inverse (world - offset = undistorted pixel ->
 * distorted pixel) with localisation noise; each point has a random descriptor, copied with small noise
 * into every tile that sees it. Distractors (random positions and descriptors) and optional confusers
 * (near copies of a point's descriptor a few px away, in one tile) make the matching non-trivial.
 * Features of each tile are shuffled, so indices carry no hint.
 */
public final class SyntheticMontage {

	public static final double[][] TABLE1 = { { 0, 0 }, { 11081.8, -10.1 }, { 90.4, 11012.2 }, { 11027.6, 11019.8 } };

	public final int tile;
	public final RadialDivisionModel model;
	public final List<TileGeometry> tiles = new ArrayList<>();
	public final List<List<Feature>> features = new ArrayList<>();
	/** Specimen point id of each feature per tile, -1 for distractors and confusers. */
	public final List<int[]> pointIds = new ArrayList<>();
	public int points;

	/**
	 * @param density specimen points per world px^2 in the overlaps
	 * @param confuserMin, confuserMax distance range (px) of confusers, 0 = none
	 */
	public SyntheticMontage(final int tile, final double k, final double xc, final double yc, final double density,
		final double noise, final double distractorFraction, final double confuserFraction, final double confuserMin,
		final double confuserMax, final long seed)
	{
		this(tile, k, xc, yc, density, noise, distractorFraction, confuserFraction, confuserMin, confuserMax, seed,
			null);
	}

	/** @param box world {x0, y0, x1, y1} to sample specimen points in (null: the whole block) */
	public SyntheticMontage(final int tile, final double k, final double xc, final double yc, final double density,
		final double noise, final double distractorFraction, final double confuserFraction, final double confuserMin,
		final double confuserMax, final long seed, final double[] box)
	{
		this.tile = tile;
		model = RadialDivisionModel.exact(tile, tile, k, xc, yc);
		final double s = tile / 12288.0;
		for (int t = 0; t < 4; t++)
			tiles.add(TileGeometry.translated("p" + (100 + t), tile, tile, TABLE1[t][0] * s, TABLE1[t][1] * s));
		final SplittableRandom rnd = new SplittableRandom(seed);
		final List<List<double[]>> raw = new ArrayList<>(); // per tile: x, y, pointId, descriptor seed row
		final List<List<byte[]>> desc = new ArrayList<>();
		for (int t = 0; t < 4; t++) {
			raw.add(new ArrayList<>());
			desc.add(new ArrayList<>());
		}
		final double margin = 60;
		double minX = Double.POSITIVE_INFINITY, minY = minX, maxX = Double.NEGATIVE_INFINITY, maxY = maxX;
		for (final TileGeometry g : tiles) {
			minX = Math.min(minX, g.offsetX());
			minY = Math.min(minY, g.offsetY());
			maxX = Math.max(maxX, g.offsetX() + tile);
			maxY = Math.max(maxY, g.offsetY() + tile);
		}
		if (box != null) {
			minX = box[0];
			minY = box[1];
			maxX = box[2];
			maxY = box[3];
		}
		final long trials = Math.round(density * (maxX - minX) * (maxY - minY));
		final double[] d = new double[2];
		for (long n = 0; n < trials; n++) {
			final double wx = minX + rnd.nextDouble() * (maxX - minX), wy = minY + rnd.nextDouble() * (maxY - minY);
			int inside = 0;
			for (final TileGeometry g : tiles)
				if (wx >= g.offsetX() - margin && wx < g.offsetX() + tile + margin && wy >= g.offsetY() - margin &&
					wy < g.offsetY() + tile + margin) inside++;
			if (inside < 2) continue;
			final byte[] base = randomDescriptor(rnd);
			final int id = points++;
			for (int t = 0; t < 4; t++) {
				final TileGeometry g = tiles.get(t);
				model.inverse(wx - g.offsetX(), wy - g.offsetY(), d);
				final double x = d[0] + noise * gauss(rnd), y = d[1] + noise * gauss(rnd);
				if (x < 0 || y < 0 || x >= tile || y >= tile) continue;
				raw.get(t).add(new double[] { x, y, id });
				desc.get(t).add(perturb(base, 3, rnd));
				if (confuserFraction > 0 && rnd.nextDouble() < confuserFraction) {
					final double a = rnd.nextDouble() * 2 * Math.PI;
					final double r = confuserMin + rnd.nextDouble() * (confuserMax - confuserMin);
					final double cx = x + r * Math.cos(a), cy = y + r * Math.sin(a);
					if (cx >= 0 && cy >= 0 && cx < tile && cy < tile) {
						raw.get(t).add(new double[] { cx, cy, -1 });
						desc.get(t).add(perturb(base, 8, rnd));
					}
				}
			}
		}
		for (int t = 0; t < 4; t++) {
			final int nd = (int) Math.round(distractorFraction * raw.get(t).size());
			for (int i = 0; i < nd; i++) {
				// distractors near the tile's edges, where the overlaps are
				final double u = rnd.nextDouble() * tile, v = rnd.nextDouble() * tile * 0.12;
				final boolean vertical = rnd.nextBoolean(), far = rnd.nextBoolean();
				final double x = vertical ? (far ? tile - 1 - v : v) : u, y = vertical ? u : (far ? tile - 1 - v : v);
				raw.get(t).add(new double[] { x, y, -1 });
				desc.get(t).add(randomDescriptor(rnd));
			}
			final List<Integer> order = new ArrayList<>();
			for (int i = 0; i < raw.get(t).size(); i++) order.add(i);
			Collections.shuffle(order, new java.util.Random(seed * 31 + t));
			final List<Feature> fs = new ArrayList<>();
			final int[] ids = new int[order.size()];
			for (int i = 0; i < order.size(); i++) {
				final double[] r = raw.get(t).get(order.get(i));
				fs.add(new Feature(r[0], r[1], 2.0, 0.0, desc.get(t).get(order.get(i))));
				ids[i] = (int) r[2];
			}
			features.add(fs);
			pointIds.add(ids);
		}
	}

	/** The report's geometry at this tile size: K scaled as 2e-11 (12288/tile)^2, centre off the middle. */
	public static SyntheticMontage report(final int tile, final double density, final long seed) {
		final double k = 2e-11 * Math.pow(12288.0 / tile, 2);
		return new SyntheticMontage(tile, k, 0.42 * tile, 0.55 * tile, density, 0.3, 0.2, 0, 0, 0, seed);
	}

	/** Feature index pairs (a, b) that see the same specimen point. */
	public int truePairs(final int ta, final int tb) {
		final java.util.Set<Integer> inA = new java.util.HashSet<>();
		for (final int id : pointIds.get(ta))
			if (id >= 0) inA.add(id);
		int n = 0;
		for (final int id : pointIds.get(tb))
			if (id >= 0 && inA.contains(id)) n++;
		return n;
	}

	public boolean isTrue(final int ta, final FeatureMatch m, final int tb) {
		final int a = pointIds.get(ta)[m.indexA];
		return a >= 0 && a == pointIds.get(tb)[m.indexB];
	}

	/** Distortion displacement of the model at an undistorted tile pixel: inverse(u) - u. */
	public double[] displacement(final double ux, final double uy) {
		final double[] d = new double[2];
		model.inverse(ux, uy, d);
		return new double[] { d[0] - ux, d[1] - uy };
	}

	private static byte[] randomDescriptor(final SplittableRandom rnd) {
		final byte[] b = new byte[128];
		for (int i = 0; i < 128; i++) b[i] = (byte) rnd.nextInt(120);
		return b;
	}

	private static byte[] perturb(final byte[] base, final double sd, final SplittableRandom rnd) {
		final byte[] b = new byte[128];
		for (int i = 0; i < 128; i++)
			b[i] = (byte) Math.max(0, Math.min(255, (int) Math.round((base[i] & 0xff) + sd * gauss(rnd))));
		return b;
	}

	static double gauss(final SplittableRandom rnd) {
		double u;
		do
			u = rnd.nextDouble();
		while (u == 0);
		return Math.sqrt(-2 * Math.log(u)) * Math.cos(2 * Math.PI * rnd.nextDouble());
	}
}
