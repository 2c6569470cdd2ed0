package org.overlaplens.fit;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.Test;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.RadialDivisionModel;

class SpatialFoldsTest {

	@Test
	void aBlockHoldsOutEveryMatchWithEitherEndInsideIt() {
		// 300 x 300 tiles, 3 x 3 blocks of 100 px: match 0 has ends in blocks (0, 0) and (2, 0); match 1 in
		// (2, 0) and (2, 2); match 2 both ends in (0, 0); match 3 on the far edges (x = 300, y = 300 -> the last
		// block)
		final double[] xa = { 10, 250, 50, 300 }, ya = { 10, 50, 99.9, 300 };
		final double[] xb = { 290, 299, 0, 300 }, yb = { 20, 250, 0, 0 };
		final SpatialFolds f = SpatialFolds.of(xa, ya, xb, yb, 300, 300, 3);
		// non-empty blocks, row-major: (0,0), (2,0), (2,2)
		assertEquals(3, f.folds(), "blocks that no match touches are no fold");
		assertArrayEquals(new int[] { 0, 0 }, f.block[0]);
		assertArrayEquals(new int[] { 2, 0 }, f.block[1]);
		assertArrayEquals(new int[] { 2, 2 }, f.block[2]);
		assertArrayEquals(new boolean[] { true, false, true, false }, f.heldOut[0]);
		assertArrayEquals(new boolean[] { true, true, false, true }, f.heldOut[1]);
		assertArrayEquals(new boolean[] { false, true, false, true }, f.heldOut[2]);
	}

	@Test
	void narrowOverlapsLeaveTheTileMiddleOutAndEveryMatchIsHeldOutOnceOrTwice() {
		final int w = 600;
		final SyntheticMatches s = SyntheticMatches.grid(w, 3, 3, 0.2);
		final List<PointMatch> m = s.matches(RadialDivisionModel.division(w, w, 0, 300, 300), 400, 0.3, 0, 3);
		final IndexedMatches d = IndexedMatches.of(m, s.sizes, s.offsets, s.ids.get(0));
		final SpatialFolds f = SpatialFolds.of(d, 3);
		// 20% strips (120 px) never reach the middle block (200..400 px), every other block holds matches
		assertEquals(8, f.folds());
		for (final int[] b : f.block) assertFalse(b[0] == 1 && b[1] == 1, "the middle block holds no match");
		final int[] times = new int[d.ta.length];
		for (final boolean[] h : f.heldOut) for (int i = 0; i < h.length; i++) if (h[i]) times[i]++;
		for (int i = 0; i < times.length; i++) {
			final int a = SpatialFolds.index(d.xa[i], d.ya[i], w, w, 3), b = SpatialFolds.index(d.xb[i], d.yb[i], w, w, 3);
			assertEquals(a == b ? 1 : 2, times[i], "match " + i);
		}
		// and a fold is a region of the camera frame: all its held-out ends of one block lie inside that block
		final boolean[] h = f.heldOut[0];
		int held = 0;
		for (int i = 0; i < h.length; i++) if (h[i]) {
			held++;
			assertTrue(d.xa[i] < 200 && d.ya[i] < 200 || d.xb[i] < 200 && d.yb[i] < 200, "match " + i);
		}
		assertTrue(held > 0);
	}

	@Test
	void foldScoresAreCappedMeanSquaresAndTheirMeansStandardError() {
		// fold 0: 1 and 3 capped at 2 -> (1 + 4) / 2; fold 1: 0 and 2 -> (0 + 4) / 2; fold 2: a gross 100 -> 4
		final double[] f = SpatialFolds.cappedMeanSquares(new double[][] { { 1, 3 }, { 0, 2 }, { 100 } }, 2);
		assertArrayEquals(new double[] { 2.5, 2, 4 }, f, 0);
		assertEquals(8.5 / 3, SpatialFolds.mean(f), 1e-15);
		final double m = 8.5 / 3, sd = Math.sqrt(((2.5 - m) * (2.5 - m) + (2 - m) * (2 - m) + (4 - m) * (4 - m)) / 2);
		assertEquals(sd / Math.sqrt(3), SpatialFolds.standardError(f), 1e-15);
		assertEquals(0, SpatialFolds.standardError(new double[] { 7 }), "one fold has no spread");
	}
}
