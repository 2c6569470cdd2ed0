package org.overlaplens.match;

import java.util.Collections;
import java.util.List;

/**
 * The region that two or more tiles share: its outline in world coordinates and, for each tile, the
 * bounding rectangle of that region in the tile's own pixel frame (exact for tiles placed by
 * translations, the bounding box of the mapped-back intersection polygon for general affines).
 * A pair's overlap is the report's "tall" (T0,T1) or "wide" (T0,T2) setting; four tiles of a 2x2 block
 * share the "4-way" region.
 */
public final class Overlap {

	/** Indices of the tiles in the list given to {@link OverlapFinder}, ascending. */
	private final int[] indices;
	private final List<TileGeometry> tiles;
	private final List<Rect> rects;
	private final double[][] worldPolygon;

	Overlap(final int[] indices, final List<TileGeometry> tiles, final List<Rect> rects,
		final double[][] worldPolygon)
	{
		this.indices = indices.clone();
		this.tiles = Collections.unmodifiableList(tiles);
		this.rects = Collections.unmodifiableList(rects);
		this.worldPolygon = worldPolygon;
	}

	public int size() {
		return indices.length;
	}

	/** Index (in the finder's input list) of the k-th tile of this overlap. */
	public int index(final int k) {
		return indices[k];
	}

	public TileGeometry tile(final int k) {
		return tiles.get(k);
	}

	public List<TileGeometry> tiles() {
		return tiles;
	}

	/** The shared region in the k-th tile's pixel frame. */
	public Rect rect(final int k) {
		return rects.get(k);
	}

	/** The shared region in the pixel frame of the tile with this input index, or null if it is not part. */
	public Rect rectOfIndex(final int tileIndex) {
		for (int k = 0; k < indices.length; k++)
			if (indices[k] == tileIndex) return rects.get(k);
		return null;
	}

	public boolean involves(final int tileIndex) {
		return rectOfIndex(tileIndex) != null;
	}

	/** The shared region's outline in world coordinates (convex polygon, a copy). */
	public double[][] worldPolygon() {
		final double[][] c = new double[worldPolygon.length][];
		for (int i = 0; i < c.length; i++) c[i] = worldPolygon[i].clone();
		return c;
	}

	/** Area of the shared region in world units squared. */
	public double worldArea() {
		return Math.abs(Polygons.signedArea(worldPolygon));
	}

	/**
	 * The report's name for this setting: "tall" for a pair overlap higher than wide in the first tile's
	 * frame (tiles side by side, like T0,T1), "wide" otherwise (one above the other, like T0,T2), and
	 * "4-way" (or "N-way") for the region more tiles share.
	 */
	public String kind() {
		if (indices.length > 2) return indices.length + "-way";
		final Rect r = rects.get(0);
		return r.height() > r.width() ? "tall" : "wide";
	}

	/** "T0,T1"-style label with the tiles' input indices. */
	public String label() {
		final StringBuilder sb = new StringBuilder();
		for (int k = 0; k < indices.length; k++) sb.append(k == 0 ? "" : ",").append('T').append(indices[k]);
		return sb.toString();
	}

	@Override
	public String toString() {
		return kind() + " overlap " + label() + " " + rects;
	}
}
