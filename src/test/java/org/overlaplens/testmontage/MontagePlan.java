package org.overlaplens.testmontage;

import java.util.Random;

/**
 * Where the tiles of a test montage lie, drawn with this package's own seeded generator: a columns x rows
 * grid stepping by (1 - overlap) of a tile, each offset moved by up to {@code jitter} px and given a random
 * sub-pixel part, the whole montage shifted to a random world origin. The offsets written to the project
 * are the true ones plus an error of exactly {@code offsetError} px in a random direction (the first tile,
 * which estimate holds fixed, is written exactly, so every pair's relative error is at most that).
 */
final class MontagePlan {

	final int columns, rows, tileWidth, tileHeight;
	/** True world position of each tile's pixel (0, 0), row-major. */
	final double[][] offsets;
	/** The positions written to project.xml. */
	final double[][] xmlOffsets;

	MontagePlan(final int tileWidth, final int tileHeight, final int columns, final int rows, final double overlap,
		final double jitter, final double offsetError, final long seed)
	{
		if (columns < 1 || rows < 1) throw new IllegalArgumentException("need at least one tile");
		this.columns = columns;
		this.rows = rows;
		this.tileWidth = tileWidth;
		this.tileHeight = tileHeight;
		final Random random = new Random(seed * 0x2545F4914F6CDD1DL + 0x9E37L);
		final double originX = 1000 * random.nextDouble() - 500, originY = 1000 * random.nextDouble() - 500;
		final int n = columns * rows;
		offsets = new double[n][];
		xmlOffsets = new double[n][];
		for (int r = 0, i = 0; r < rows; r++) for (int c = 0; c < columns; c++, i++) {
			final double jx = jitter * (2 * random.nextDouble() - 1), jy = jitter * (2 * random.nextDouble() - 1);
			offsets[i] = new double[] { originX + c * (1 - overlap) * tileWidth + jx, originY + r * (1 - overlap) *
				tileHeight + jy };
			final double angle = 2 * Math.PI * random.nextDouble();
			final double e = i == 0 ? 0 : offsetError;
			xmlOffsets[i] = new double[] { offsets[i][0] + e * Math.cos(angle), offsets[i][1] + e * Math.sin(angle) };
		}
	}

	int size() {
		return offsets.length;
	}
}
