package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.Test;
import org.overlaplens.fit.FitOptions;

/** plan (issue 30 item 4): predicted whole-tile uncertainty per acquisition, by the verdict's uncertainty model. */
class AcquisitionPlanTest {

	static AcquisitionPlan.Options options() {
		final AcquisitionPlan.Options o = new AcquisitionPlan.Options();
		o.width = 512;
		o.height = 432;
		o.density = 3000;
		o.fit = FitOptions.reportMethod();
		return o;
	}

	@Test
	void moreOverlapPinsTheLensBetterAndTheSameInputGivesTheSameTable() {
		final List<AcquisitionPlan.Row> a = AcquisitionPlan.run(options()), b = AcquisitionPlan.run(options());
		assertEquals(AcquisitionPlan.CHOICES.length, a.size());
		for (int i = 0; i < a.size(); i++) assertEquals(a.get(i).toString(), b.get(i).toString());
		final AcquisitionPlan.Row report = a.get(0), pinned = a.get(5);
		assertEquals("2x2 @ 10%", report.acquisition);
		assertEquals("3x3 @ 50%", pinned.acquisition);
		assertNull(report.failure);
		assertTrue(pinned.uncertaintyMax < 0.5 * report.uncertaintyMax, pinned + " / " + report);
		assertTrue(pinned.matches > 5 * report.matches);
		// the prediction is honest: the fitted correction's real error is of the order of its uncertainty
		assertTrue(pinned.errorRms < 5 * pinned.uncertaintyRms + 0.01, pinned.toString());
	}
}
