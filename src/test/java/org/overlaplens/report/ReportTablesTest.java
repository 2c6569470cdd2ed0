package org.overlaplens.report;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.overlaplens.analysis.BandRegression;
import org.overlaplens.fit.FitOptions;
import org.overlaplens.fit.LensEstimator;
import org.overlaplens.fit.LensFit;
import org.overlaplens.fit.OffsetSweep;
import org.overlaplens.fit.SyntheticMatches;
import org.overlaplens.model.RadialDivisionModel;

/** The tables of report.html and Fiji's results: the correction in px where it moves the tile, Table 2's r2, the sweep's best cell. */
class ReportTablesTest {

	@Test
	void theCorrectionIsGivenInPxAtTheCornersAndEdgeMidpoints() {
		final RadialDivisionModel m = RadialDivisionModel.division(1001, 801, 4e-9, 500, 400);
		final List<List<String>> rows = ReportTables.corrections(m);
		assertEquals(9, rows.size());
		assertEquals("top left", rows.get(0).get(0));
		assertEquals("middle", rows.get(4).get(0));
		assertEquals("0.000", rows.get(4).get(5), "the centre does not move");
		final double[] c = new double[2];
		m.apply(1000, 800, c);
		assertEquals(Math.hypot(c[0] - 1000, c[1] - 800), Double.parseDouble(rows.get(8).get(5)), 0.0006,
			"bottom right");
		assertTrue(Double.parseDouble(rows.get(8).get(6)) < Double.parseDouble(rows.get(8).get(5)),
			"modulo affine is smaller: the scale is gone");
	}

	/** A Table 2 band of 2 points is marked as too few, not shown with the r2 = 1 of a line through two points. */
	@Test
	void table2RowsWithTooFewPointsAreMarked() {
		final List<BandRegression.Band> bands = BandRegression.compute(Collections.singletonList(
			new org.overlaplens.analysis.PairDifferences("T0T1", new double[] { 10, 50 }, new double[] { 10, 20 },
				new double[] { 0.1, 0.7 }, new double[] { 0.2, 0.3 })), 300, 300, 4);
		BandRegression.Band two = null;
		for (final BandRegression.Band b : bands) if (b.n == 2 && b.direction.equals(BandRegression.HORIZONTAL)) two = b;
		assertTrue(two != null && Math.abs(two.r2 - 1) < 1e-9, "two points: r2 = 1");
		assertEquals("- (n < 5: too few points for a line)", ReportTables.r2(two));
	}

	@Test
	void aSweepCellThatRanOffIsNotTheBestWithoutSayingSo() {
		final SyntheticMatches sm = SyntheticMatches.report(1024);
		final LensFit fit = LensEstimator.estimate(sm.matches(RadialDivisionModel.division(1024, 1024, 1e-8, 520, 500),
			600, 0.3, 0.02, 3), sm.sizes, sm.perturbedOffsets(2, 4), "T0", FitOptions.reportMethod());
		final List<OffsetSweep.Row> rows = Arrays.asList(new OffsetSweep.Row(0, 0, 5e-9, 400, 380, 0.30, 0.30, true, 40),
			new OffsetSweep.Row(4, 0, -1.3e-15, 162252, -28413, 0.20, 0.20, true, 90));
		final EstimateRun.Sweep sweep = new EstimateRun.Sweep("6", new double[] { 0, 4 }, new double[] { 0 }, rows);
		final Map<String, List<List<String>>> t = ReportTables.tables(fit, EstimateRun.Analyses.none("none"), sweep);
		final List<List<String>> s = t.get("Offset sweep");
		assertEquals("lowest objective that did not run off", s.get(1).get(0));
		assertEquals("0", s.get(1).get(1));
		assertTrue(s.get(2).get(0).contains("ran off"), s.toString());
	}
}
