package org.overlaplens.synth;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.SplittableRandom;

/**
 * Where the tiles of a synthetic montage lie: tiles of {@code tileSize} x {@code tileHeight} px on a grid of
 * {@code columns} x {@code rows}, each with its true offset in world (montage) pixels.
 * <p>
 * The 2x2 layout is the report's Table 1 (T0..T3 at (0,0), (11081.8,-10.1), (90.4,11012.2),
 * (11027.6,11019.8) for 12288 px tiles) scaled to the tile size; other grids step by about 90% of a tile
 * (about 10% overlap, as in Table 1) with small seeded irregularities of up to ~0.8% of a tile.
 */
public final class MontageGeometry {

	/** Table 1 of the report: offsets of T0..T3 for 12288 px tiles (T0 r0c0, T1 r0c1, T2 r1c0, T3 r1c1). */
	public static final double REPORT_TILE = 12288;
	public static final double[][] REPORT_OFFSETS = {
		{ 0.0, 0.0 }, { 11081.8, -10.1 }, { 90.4, 11012.2 }, { 11027.6, 11019.8 } };

	/** Grid step as a fraction of the tile (Table 1: 11081.8 / 12288 = 0.902). */
	public static final double STEP = 0.9;
	/** Largest irregularity of a grid offset as a fraction of the tile (Table 1: 90.4 / 12288 = 0.0074). */
	public static final double JITTER = 0.008;

	/** One tile: its place in the grid, its name (file stem) and its true offset. */
	public static final class Tile {
		public final int index, row, column;
		public final String name;
		public final double x, y;

		public Tile(final int index, final int row, final int column, final double x, final double y) {
			this.index = index;
			this.row = row;
			this.column = column;
			this.name = "tile_r" + row + "_c" + column;
			this.x = x;
			this.y = y;
		}
	}

	/** Tile width (tileSize) and height, px. */
	public final int tileSize, tileHeight, columns, rows;
	private final List<Tile> tiles;

	private MontageGeometry(final int tileSize, final int tileHeight, final int columns, final int rows, final List<Tile> tiles) {
		this.tileSize = tileSize;
		this.tileHeight = tileHeight;
		this.columns = columns;
		this.rows = rows;
		this.tiles = Collections.unmodifiableList(tiles);
	}

	/**
	 * A columns x rows grid of tiles; 2x2 is the report's Table 1 scaled to the tile size, others a grid
	 * with about 10% overlap and irregularities drawn from {@code seed}.
	 */
	public static MontageGeometry grid(final int tileSize, final int columns, final int rows, final long seed) {
		return grid(tileSize, columns, rows, seed, Double.NaN);
	}

	/**
	 * The same with the given overlap (fraction of a tile, 0..0.9) between grid neighbours: every layout,
	 * 2x2 too, is then a regular grid stepping (1 - overlap) tiles with the seeded irregularities. NaN: the
	 * default above.
	 */
	public static MontageGeometry grid(final int tileSize, final int columns, final int rows, final long seed,
		final double overlap)
	{
		return grid(tileSize, tileSize, columns, rows, seed, overlap);
	}

	/** The same with tiles of width x height px: x offsets scale with the width, y offsets with the height. */
	public static MontageGeometry grid(final int tileSize, final int tileHeight, final int columns, final int rows,
		final long seed, final double overlap)
	{
		if (!Double.isNaN(overlap) && !(overlap >= 0 && overlap <= 0.9))
			throw new IllegalArgumentException("overlap must be 0 to 0.9 of a tile");
		final double step = Double.isNaN(overlap) ? STEP : 1 - overlap;
		if (tileHeight < 16) throw new IllegalArgumentException("tile size must be at least 16 px");
		if (tileSize < 16) throw new IllegalArgumentException("tile size must be at least 16 px");
		if (columns < 1 || rows < 1 || (long) columns * rows > 10000)
			throw new IllegalArgumentException("layout must have 1 to 10000 tiles");
		final List<Tile> tiles = new ArrayList<>();
		if (columns == 2 && rows == 2 && Double.isNaN(overlap)) {
			final double s = tileSize / REPORT_TILE, sy = tileHeight / REPORT_TILE;
			for (int i = 0; i < 4; i++)
				tiles.add(new Tile(i, i / 2, i % 2, REPORT_OFFSETS[i][0] * s, REPORT_OFFSETS[i][1] * sy));
		}
		else {
			final SplittableRandom random = new SplittableRandom(LatticeNoise.mix(seed ^ 0x6E0L));
			for (int r = 0, i = 0; r < rows; r++) for (int c = 0; c < columns; c++, i++) {
				// the first tile stays at the origin, like T0
				final double jx = i == 0 ? 0 : JITTER * (2 * random.nextDouble() - 1);
				final double jy = i == 0 ? 0 : JITTER * (2 * random.nextDouble() - 1);
				tiles.add(new Tile(i, r, c, round1((c * step + jx) * tileSize), round1((r * step + jy) * tileHeight)));
			}
		}
		return new MontageGeometry(tileSize, tileHeight, columns, rows, tiles);
	}

	/** Tiles in row-major order (index 0 = row 0, column 0). */
	public List<Tile> tiles() {
		return tiles;
	}

	public String layout() {
		return columns + "x" + rows;
	}

	/** Offsets to 0.1 px, like Table 1 (keeps truth.json and the XML readable). */
	private static double round1(final double v) {
		return Math.rint(v * 10) / 10;
	}
}
