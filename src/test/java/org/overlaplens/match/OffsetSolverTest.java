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

	@Test
	void anAmbiguousPairTakesThePeakItsLoopAgreesWith() {
		// issue 13: on a grating one pair of a 2x2 block took the peak a period off, and the least squares
		// spread the error over the whole block (a tile 3 px off was moved by tens of px)
		final double[][] truth = { { 0, 0 }, { -3, 2 }, { 4, -5 }, { -2, -6 } };
		final int[] a = { 0, 0, 0, 1, 1, 2 }, b = { 1, 2, 3, 2, 3, 3 };
		final List<TranslationEstimate> e = new ArrayList<>();
		for (int k = 0; k < a.length; k++) {
			final double dx = truth[b[k]][0] - truth[a[k]][0], dy = truth[b[k]][1] - truth[a[k]][1];
			final List<double[]> alt = new ArrayList<>();
			alt.add(new double[] { dx + 50, dy, 80 });
			e.add(new TranslationEstimate(dx, dy, 400, 90, 0.3, alt));
		}
		// pair T0,T2 chose the peak a period off; its alternative is the true one
		final TranslationEstimate wrong = e.get(1);
		final List<double[]> alt = new ArrayList<>();
		alt.add(new double[] { wrong.dx, wrong.dy, 85 });
		e.set(1, new TranslationEstimate(wrong.dx - 50, wrong.dy, 400, 90, 0.3, alt));
		final double[][] plain = OffsetSolver.solve(4, 0, a, b, e, 20);
		assertTrue(Math.abs(plain[2][0] - truth[2][0]) > 10, "the plain solution is pulled off: " + Arrays.deepToString(
			plain));
		final OffsetSolver.Solution s = OffsetSolver.consistent(4, 0, a, b, e, 20);
		assertEquals(Arrays.asList(1), s.switched);
		assertTrue(s.inconsistent.isEmpty(), s.inconsistent.toString());
		for (int t = 0; t < 4; t++) {
			assertEquals(truth[t][0], s.shift[t][0], 1e-9, "tile " + t);
			assertEquals(truth[t][1], s.shift[t][1], 1e-9, "tile " + t);
		}
		assertTrue(s.estimates.get(1).isAmbiguous());
		assertEquals(wrong.dx - 50, s.estimates.get(1).alternatives.get(0)[0], 0);
	}

	@Test
	void aPairThatDisagreesWithItsLoopIsListed() {
		final int[] a = { 0, 0, 1 }, b = { 1, 2, 2 };
		final List<TranslationEstimate> e = new ArrayList<>();
		e.add(new TranslationEstimate(1, 0, 100, 90, 0.3));
		e.add(new TranslationEstimate(2, 0, 100, 90, 0.3));
		// tile 2 - tile 1 should be 1; this one says 31 and has no alternative
		e.add(new TranslationEstimate(31, 0, 100, 90, 0.3));
		final OffsetSolver.Solution s = OffsetSolver.consistent(3, 0, a, b, e, 20);
		assertTrue(s.switched.isEmpty());
		assertTrue(s.inconsistent.contains(2), s.inconsistent.toString());
		// a chain (no loop) is never inconsistent
		final OffsetSolver.Solution chain = OffsetSolver.consistent(3, 0, new int[] { 0, 1 }, new int[] { 1, 2 }, e
			.subList(0, 2), 20);
		assertTrue(chain.inconsistent.isEmpty() && chain.switched.isEmpty());
	}

	@Test
	void aWeakPairAPeriodOffIsOutvotedByItsLoopsNotAveraged() {
		// the hunt: period 24 px, 512 px tiles at 20% overlap, offsets 3-8 px off: pair T0,T3 (76 matches) took a
		// peak 41 px away (its true one not in its list) and T3 landed half a period off, overruling T1,T3 (389)
		// and T2,T3 (305), which agreed on the right place
		final double[][] truth = { { 0, 0 }, { 5, -3 }, { -4, 7 }, { 8, 6 } };
		final int[] a = { 0, 0, 0, 1, 1, 2 }, b = { 1, 2, 3, 2, 3, 3 };
		final int[] support = { 300, 280, 76, 90, 389, 305 };
		final List<TranslationEstimate> e = new ArrayList<>();
		for (int k = 0; k < a.length; k++)
			e.add(new TranslationEstimate(truth[b[k]][0] - truth[a[k]][0], truth[b[k]][1] - truth[a[k]][1], 2 *
				support[k], support[k], 0.3));
		e.set(2, new TranslationEstimate(e.get(2).dx + 41, e.get(2).dy - 2, 300, 76, 0.4));
		final double[][] plain = OffsetSolver.solve(4, 0, a, b, e, 12);
		assertTrue(Math.abs(plain[3][0] - truth[3][0]) > 5, "least squares alone is pulled off: " + Arrays.deepToString(
			plain));
		final OffsetSolver.Solution s = OffsetSolver.consistent(4, 0, a, b, e, 12);
		for (int t = 0; t < 4; t++) {
			assertEquals(truth[t][0], s.shift[t][0], 1e-9, "tile " + t);
			assertEquals(truth[t][1], s.shift[t][1], 1e-9, "tile " + t);
		}
		assertEquals(Arrays.asList(2), s.inconsistent, "the outvoted pair is listed");
		assertTrue(s.unresolved.isEmpty(), s.unresolved.toString());
		// two loops that disagree with nothing to tell which pair is wrong: unresolved, for the caller to refuse
		final List<TranslationEstimate> tri = new ArrayList<>();
		tri.add(new TranslationEstimate(1, 0, 100, 90, 0.3));
		tri.add(new TranslationEstimate(2, 0, 100, 90, 0.3));
		tri.add(new TranslationEstimate(31, 0, 100, 90, 0.3));
		final OffsetSolver.Solution u = OffsetSolver.consistent(3, 0, new int[] { 0, 0, 1 }, new int[] { 1, 2, 2 }, tri,
			20);
		assertEquals(Arrays.asList(0, 1, 2), u.unresolved);
	}
}
