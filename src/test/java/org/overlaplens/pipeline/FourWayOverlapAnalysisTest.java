package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.overlaplens.match.TileGeometry;

class FourWayOverlapAnalysisTest {

	/** A cols x rows grid of 100 px tiles, 20 px overlaps, row-major; tile (c, r) moved by shift[r*cols+c]. */
	private static List<TileGeometry> grid(final int cols, final int rows, final double[][] shift) {
		final List<TileGeometry> g = new ArrayList<>();
		for (int r = 0; r < rows; r++) for (int c = 0; c < cols; c++) {
			final double[] s = shift == null ? new double[2] : shift[r * cols + c];
			g.add(TileGeometry.translated("t" + r + c, 100, 100, 80 * c + s[0], 80 * r + s[1]));
		}
		return g;
	}

	private static int[] block(final List<TileGeometry> g) {
		return FourWayOverlapAnalysis.centralBlock(g);
	}

	/** issue 16: the method's analyses on any grid, on the 4-way overlap nearest the montage centre. */
	@Test
	void theBlockNearestTheCentreOfAnyGrid() {
		assertArrayEquals(new int[] { 0, 1, 2, 3 }, block(grid(2, 2, null)));
		// 3x3: four blocks equally near, the first wins (deterministic)
		assertArrayEquals(new int[] { 0, 1, 3, 4 }, block(grid(3, 3, null)));
		// 4x3: the middle column pair of blocks; 5x5 the blocks round the centre tile, first of them
		assertArrayEquals(new int[] { 1, 2, 5, 6 }, block(grid(4, 3, null)));
		assertArrayEquals(new int[] { 6, 7, 11, 12 }, block(grid(5, 5, null)));
		// 4x4: the exact centre block
		assertArrayEquals(new int[] { 5, 6, 9, 10 }, block(grid(4, 4, null)));
		// a 3x3 whose left column sits 10 px right: montage centre x 135, the left blocks' 95, the right ones' 170;
		// in y both rows tie, the upper wins
		final double[][] s = new double[9][2];
		for (int r = 0; r < 3; r++) s[r * 3][0] = 10;
		assertArrayEquals(new int[] { 1, 2, 4, 5 }, block(grid(3, 3, s)));
	}

	/**
	 * A pixel of offset correction does not change the block: the 3x3's four central blocks stay tied under
	 * sub-tie jitter (1 px of 100), so --list-tiles (project positions) and the run (corrected) agree.
	 */
	@Test
	void aPixelOfJitterKeepsTheTiedFirstBlock() {
		final double[][] s = new double[9][2];
		final java.util.Random random = new java.util.Random(3);
		for (int seed = 0; seed < 20; seed++) {
			for (final double[] t : s) {
				t[0] = 2 * random.nextDouble() - 1;
				t[1] = 2 * random.nextDouble() - 1;
			}
			assertArrayEquals(new int[] { 0, 1, 3, 4 }, block(grid(3, 3, s)), "jitter draw " + seed);
		}
	}

	@Test
	void noBlockWithoutAFourWayOverlap() {
		assertNull(block(grid(4, 1, null)));
		assertNull(block(grid(3, 1, null)));
		// 2x2 whose corners do not meet (the right column far down)
		final double[][] s = { { 0, 0 }, { 0, 90 }, { 0, 0 }, { 0, 90 } };
		assertNull(block(grid(2, 2, s)));
	}
}
