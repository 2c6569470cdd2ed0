package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;

import java.util.Collections;

import org.junit.jupiter.api.Test;
import org.overlaplens.fit.OffsetSweep;
import org.overlaplens.report.EstimateRun;

/** The layer's records as report/ takes them: the same data, no copy that could drift. */
class LayerReportTest {

	@Test
	void theAnalysesAndTheSweepAreHandedOverAsTheyAre() {
		final FourWayOverlapAnalysis a = new FourWayOverlapAnalysis();
		a.note = "no four tiles share an overlap";
		final EstimateRun.Analyses r = LayerReport.analyses(a);
		assertNull(r.patches);
		assertNull(r.region);
		assertEquals(a.note, r.note);
		assertNull(LayerReport.sweep(null), "no sweep ran");
		final LayerEstimate.Sweep s = new LayerEstimate.Sweep("6", new double[] { 0, 4 }, new double[] { 0 },
			Collections.singletonList(new OffsetSweep.Row(0, 0, 5e-9, 400, 380, 0.3, 0.3, true, 40)));
		final EstimateRun.Sweep t = LayerReport.sweep(s);
		assertEquals("6", t.movedTile);
		assertSame(s.rows, t.rows);
		assertSame(s.dxs, t.dxs);
	}
}
