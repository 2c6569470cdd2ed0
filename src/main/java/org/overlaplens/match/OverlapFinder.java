package org.overlaplens.match;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;

/**
 * Finds which tiles of a layer overlap, and where, in each tile's own pixel frame. Tiles placed by
 * translations get exact rectangles; general affines get the bounding rectangle of the world
 * intersection polygon mapped back into the tile (clipped to the tile).
 */
public final class OverlapFinder {

	private OverlapFinder() {}

	/** Every pair (i &lt; j, input order) whose shared area exceeds minArea world px^2, in (i, j) order. */
	public static List<Overlap> pairs(final List<TileGeometry> tiles, final double minArea) {
		final List<Overlap> out = new ArrayList<>();
		for (int i = 0; i < tiles.size(); i++)
			for (int j = i + 1; j < tiles.size(); j++) {
				final Overlap o = shared(tiles, new int[] { i, j });
				if (o != null && o.worldArea() > minArea) out.add(o);
			}
		return out;
	}

	/** Every overlapping pair with a positive shared area. */
	public static List<Overlap> pairs(final List<TileGeometry> tiles) {
		return pairs(tiles, 0);
	}

	/**
	 * The region all tiles with these input indices share (e.g. the report's 4-way region of a 2x2 block),
	 * or null when they share none.
	 */
	public static Overlap shared(final List<TileGeometry> tiles, final int... indices) {
		final int[] idx = indices.clone();
		Arrays.sort(idx);
		final List<TileGeometry> ts = new ArrayList<>();
		for (final int i : idx) ts.add(tiles.get(i));
		boolean translations = true;
		for (final TileGeometry t : ts) translations &= t.isTranslation();
		final double[][] poly;
		if (translations) {
			double x0 = Double.NEGATIVE_INFINITY, y0 = x0, x1 = Double.POSITIVE_INFINITY, y1 = x1;
			for (final TileGeometry t : ts) {
				x0 = Math.max(x0, t.offsetX());
				y0 = Math.max(y0, t.offsetY());
				x1 = Math.min(x1, t.offsetX() + t.width);
				y1 = Math.min(y1, t.offsetY() + t.height);
			}
			if (!(x1 > x0 && y1 > y0)) return null;
			poly = new double[][] { { x0, y0 }, { x1, y0 }, { x1, y1 }, { x0, y1 } };
		}
		else {
			double[][] p = Polygons.positive(ts.get(0).worldCorners());
			for (int k = 1; k < ts.size() && p.length > 0; k++)
				p = Polygons.clip(p, Polygons.positive(ts.get(k).worldCorners()));
			if (p.length < 3 || !(Math.abs(Polygons.signedArea(p)) > 0)) return null;
			poly = p;
		}
		final List<Rect> rects = new ArrayList<>();
		for (final TileGeometry t : ts) {
			final Rect r = translations ? new Rect(poly[0][0] - t.offsetX(), poly[0][1] - t.offsetY(), poly[2][0] -
				t.offsetX(), poly[2][1] - t.offsetY()) : localBounds(t, poly);
			rects.add(r);
		}
		return new Overlap(idx, ts, rects, poly);
	}

	/** Bounding rectangle of a world polygon in a tile's pixel frame, clipped to the tile. */
	private static Rect localBounds(final TileGeometry t, final double[][] poly) {
		double x0 = Double.POSITIVE_INFINITY, y0 = x0, x1 = Double.NEGATIVE_INFINITY, y1 = x1;
		final double[] p = new double[2];
		for (final double[] v : poly) {
			t.toLocal(v[0], v[1], p);
			x0 = Math.min(x0, p[0]);
			y0 = Math.min(y0, p[1]);
			x1 = Math.max(x1, p[0]);
			y1 = Math.max(y1, p[1]);
		}
		return new Rect(x0, y0, x1, y1).intersect(new Rect(0, 0, t.width, t.height));
	}

	/**
	 * Where to extract a tile's features: the tile's rectangle of every overlap it takes part in, grown by
	 * margin (choose it at least as large as the offset error the translation estimate must tolerate) and
	 * clipped to the tile; rectangles covered by another one are dropped, duplicates merged. Sorted by
	 * (y0, x0) so the result does not depend on the order of the overlaps.
	 */
	public static List<Rect> featureRegion(final int tileIndex, final List<Overlap> overlaps, final double margin) {
		TileGeometry tile = null;
		final List<Rect> grown = new ArrayList<>();
		for (final Overlap o : overlaps) {
			for (int k = 0; k < o.size(); k++) {
				if (o.index(k) != tileIndex) continue;
				tile = o.tile(k);
				final Rect r = o.rect(k).grow(margin).intersect(new Rect(0, 0, tile.width, tile.height));
				if (!r.isEmpty()) grown.add(r);
			}
		}
		grown.sort(Comparator.comparingDouble((Rect r) -> r.y0).thenComparingDouble(r -> r.x0).thenComparingDouble(
			r -> -r.area()));
		final List<Rect> out = new ArrayList<>();
		for (int i = 0; i < grown.size(); i++) {
			final Rect r = grown.get(i);
			boolean covered = false;
			// drop r when another rectangle covers it; of equal ones keep the first
			for (int j = 0; j < grown.size() && !covered; j++)
				covered = j != i && grown.get(j).covers(r) && (!r.covers(grown.get(j)) || j < i);
			if (!covered) out.add(r);
		}
		return out;
	}

	/** True when (x, y) of the tile lies in one of the rectangles (e.g. to keep features of a region). */
	public static boolean inRegion(final List<Rect> region, final double x, final double y) {
		for (final Rect r : region)
			if (r.contains(x, y)) return true;
		return false;
	}
}
