package org.overlaplens.fit;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.util.AtomicFiles;

class OffsetSweepTest {

	@Test
	void rangesParse() {
		assertEquals(21, OffsetSweep.range("-50:50:5").length);
		assertArrayEquals(new double[] { -10, -5, 0, 5, 10 }, OffsetSweep.range("-10:10:5"), 0);
		assertThrows(OverlapLensException.class, () -> OffsetSweep.range("1:0:1"));
		assertThrows(OverlapLensException.class, () -> OffsetSweep.range("a:b"));
	}

	/** The report's grid: 21 x 5 = 105 cells; with R2 the best cell sits at the true offset error. */
	@Test
	void sweepFindsTheOffsetErrorWithR2(@TempDir final Path dir) throws Exception {
		final int w = 2048;
		final SyntheticMatches s = new SyntheticMatches(w, w).tile("T0", 0, 0).tile("T1", 11081.8 / 6, -10.1 / 6);
		final RadialDivisionModel truth = RadialDivisionModel.division(w, w, 3e-9, 1060, 990);
		final List<PointMatch> m = s.matches(truth, 1000, 0.3, 0, 4);
		// the "XML" offset of T1 is 10 px too far left and 5 px too high: the sweep should undo it
		final java.util.Map<String, double[]> off = new java.util.LinkedHashMap<>(s.offsets);
		off.put("T1", new double[] { s.offsets.get("T1")[0] - 10, s.offsets.get("T1")[1] - 5 });
		final FitOptions o = FitOptions.reportMethod();
		o.regularizer = Regularizer.R2;
		final MeanDistanceObjective f = SweepObjective.of(m, s.sizes, off, "T0", o);
		final double[] dxs = OffsetSweep.range("-50:50:5"), dys = OffsetSweep.range("-10:10:5");
		assertEquals(1, SweepObjective.tileIndex(m, "T0", "T1"));
		final List<OffsetSweep.Row> rows = OffsetSweep.run(f, SweepObjective.tileIndex(m, "T0", "T1"), dxs, dys);
		assertEquals(105, rows.size());
		final OffsetSweep.Row best = OffsetSweep.best(rows);
		assertEquals(10, best.dx, 0);
		assertEquals(5, best.dy, 0);
		assertEquals(3e-9, best.k, 0.1 * 3e-9);
		for (final OffsetSweep.Row r : rows) assertTrue(r.evaluations > 0 && Double.isFinite(r.d));
		AtomicFiles.write(dir.resolve("sweep.csv"), org.overlaplens.io.AnalysisCsv.sweep(rows));
		final List<String> lines = Files.readAllLines(dir.resolve("sweep.csv"));
		assertEquals("dx,dy,K,xc,yc,D,converged,evaluations,objective", lines.get(0));
		assertEquals(106, lines.size());
	}

	/**
	 * Issue 16: a cell whose centre ran far outside the tile (K ~ 1e-15, a shift plus a linear field) or whose
	 * K displaces nothing must not be reported as the best, whatever its objective, and the warning names it.
	 */
	@Test
	void cellsThatRanOffAreNeverTheBestWithoutAWarning() {
		final int w = 2048;
		final OffsetSweep.Row lens = new OffsetSweep.Row(0, 0, 2e-9, 1000, 1020, 0.31, 0.31, true, 50),
			far = new OffsetSweep.Row(5, 0, -1.3e-15, 162252, -28413, 0.25, 0.25, true, 80),
			flat = new OffsetSweep.Row(0, 5, 1e-16, 1000, 1000, 0.28, 0.28, true, 80);
		assertTrue(OffsetSweep.ranOff(far, w, w), "centre a tile and more outside");
		assertTrue(OffsetSweep.ranOff(flat, w, w), "K of no size");
		assertTrue(!OffsetSweep.ranOff(lens, w, w));
		final List<OffsetSweep.Row> rows = java.util.Arrays.asList(lens, far, flat);
		assertEquals(far, OffsetSweep.best(rows), "the lowest objective");
		assertEquals(lens, OffsetSweep.bestSettled(rows, w, w));
		final String warning = OffsetSweep.ranOffWarning(rows, w, w);
		assertTrue(warning.contains("dx=5 dy=0") && warning.contains("centre more than a tile outside".replace(
			"centre more", "centre is more")) && warning.contains("the best cell that did not is dx=0 dy=0"), warning);
		final OffsetSweep.Row flatAbove = new OffsetSweep.Row(0, 5, 1e-16, 1000, 1000, 0.35, 0.35, true, 80);
		assertEquals(null, OffsetSweep.ranOffWarning(java.util.Arrays.asList(lens, flatAbove), w, w), "the best is a lens");
		assertEquals(null, OffsetSweep.bestSettled(java.util.Arrays.asList(far, flat), w, w));
		assertTrue(OffsetSweep.ranOffWarning(java.util.Arrays.asList(far, flat), w, w).contains("every cell ran off"));
	}

	/** The two starts of each cell run side by side with threads > 1: the same rows as one after the other. */
	@Test
	void rowsDoNotDependOnTheThreadCount() {
		final int w = 1024;
		final SyntheticMatches s = new SyntheticMatches(w, w).tile("T0", 0, 0).tile("T1", 11081.8 / 12, -10.1 / 12);
		final RadialDivisionModel truth = RadialDivisionModel.division(w, w, 1.2e-8, 530, 495);
		final List<PointMatch> m = s.matches(truth, 1000, 0.3, 0, 4);
		final FitOptions o = FitOptions.reportMethod();
		o.regularizer = Regularizer.R2;
		final MeanDistanceObjective f = SweepObjective.of(m, s.sizes, s.offsets, "T0", o);
		final double[] dxs = { -4, 0, 4 }, dys = { -2, 2 };
		final List<OffsetSweep.Row> one = OffsetSweep.run(f, 1, dxs, dys, 1), two = OffsetSweep.run(f, 1, dxs, dys, 3);
		assertEquals(one.size(), two.size());
		for (int i = 0; i < one.size(); i++) {
			final OffsetSweep.Row a = one.get(i), b = two.get(i);
			assertArrayEquals(new double[] { a.dx, a.dy, a.k, a.xc, a.yc, a.d, a.objective }, new double[] { b.dx, b.dy,
				b.k, b.xc, b.yc, b.d, b.objective }, 0, "cell " + i);
			assertEquals(a.evaluations, b.evaluations);
		}
	}
}
