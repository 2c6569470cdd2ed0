package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.Test;
import org.overlaplens.fit.FitOptions;

/** plan (issue 30 item 4): predicted whole-tile uncertainty per acquisition, by the verdict's uncertainty model. */
class AcquisitionPlanTest {

	private static final Progress QUIET = (stage, message) -> {};

	static AcquisitionPlan.Options options() {
		final AcquisitionPlan.Options o = new AcquisitionPlan.Options();
		o.width = 512;
		o.height = 432;
		o.density = 3000;
		o.fit = FitOptions.reportMethod();
		return o;
	}

	/** Each geometry is a step of the progress; a stop request ends the run as a cancelled one. */
	@Test
	void reportsEachGeometryAndStopsWhenAsked() {
		final List<String> steps = new java.util.ArrayList<>();
		AcquisitionPlan.run(options(), new Progress() {
			@Override
			public void stage(final String stage, final String message) {}

			@Override
			public void step(final String stage, final int done, final int total, final String message) {
				steps.add(done + "/" + total + " " + message);
			}
		});
		assertEquals(AcquisitionPlan.CHOICES.length, steps.size());
		assertEquals("1/" + AcquisitionPlan.CHOICES.length + " 2x2 @ 10%", steps.get(0));
		final org.overlaplens.OverlapLensException e = org.junit.jupiter.api.Assertions.assertThrows(
			org.overlaplens.OverlapLensException.class, () -> AcquisitionPlan.run(options(), new Progress() {
				@Override
				public void stage(final String stage, final String message) {}

				@Override
				public boolean cancelled() {
					return true;
				}
			}));
		assertEquals(org.overlaplens.OverlapLensException.Kind.CANCELLED, e.kind());
	}

	@Test
	void moreOverlapPinsTheLensBetterAndTheSameInputGivesTheSameTable() {
		final List<AcquisitionPlan.Row> a = AcquisitionPlan.run(options(), QUIET), b = AcquisitionPlan.run(options(), QUIET);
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
