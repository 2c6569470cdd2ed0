package org.overlaplens.match;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import org.junit.jupiter.api.Test;

class OffsetSolverTest {

	@Test
	void consistentLoopIsSolvedExactlyAndAnOutlierPairIsOutvoted() {
		// true shifts of tiles 1..3 relative to tile 0
		final double[][] truth = { { 0, 0 }, { -37, 45 }, { 12, -8 }, { 5, 30 } };
		final int[] a = { 0, 0, 0, 1, 1, 2 }, b = { 1, 2, 3, 2, 3, 3 };
		final List<TranslationEstimate> e = new ArrayList<>();
		for (int k = 0; k < a.length; k++)
			e.add(new TranslationEstimate(truth[b[k]][0] - truth[a[k]][0], truth[b[k]][1] - truth[a[k]][1], 100, 90,
				0.3));
		final double[][] c = OffsetSolver.solve(4, 0, a, b, e, 20);
		for (int t = 0; t < 4; t++) {
			assertEquals(truth[t][0], c[t][0], 1e-9);
			assertEquals(truth[t][1], c[t][1], 1e-9);
		}
		// one pair off by 10 px with little support hardly moves the well-supported solution
		e.set(3, new TranslationEstimate(e.get(3).dx + 10, e.get(3).dy, 40, 30, 0.3));
		final double[][] d = OffsetSolver.solve(4, 0, a, b, e, 20);
		assertTrue(Math.abs(d[2][0] - truth[2][0]) < 2 && Math.abs(d[1][0] - truth[1][0]) < 2, Arrays.deepToString(d));
	}

	@Test
	void unreliablePairsAreIgnoredAndUnconnectedTilesReported() {
		final int[] a = { 0, 1 }, b = { 1, 2 };
		final List<TranslationEstimate> e = Arrays.asList(new TranslationEstimate(3, 4, 100, 90, 0.2),
			new TranslationEstimate(50, 50, 100, 3, 5));
		final double[][] c = OffsetSolver.solve(3, 0, a, b, e, 20);
		assertEquals(3, c[1][0], 1e-12);
		assertEquals(4, c[1][1], 1e-12);
		assertNull(c[2]);
	}
}
