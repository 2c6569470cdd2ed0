package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;

class ProgressTest {

	@Test
	void consoleLinesNameTheStage() {
		final StringWriter s = new StringWriter();
		final Progress p = Progress.console(new PrintWriter(s));
		p.stage("fit", "done");
		p.warning("careful");
		assertEquals("[fit] done\n[warning] careful\n", s.toString().replace(System.lineSeparator(), "\n"));
	}

	@Test
	void plainLinesPrefixOnlyTheWarnings() {
		final StringWriter s = new StringWriter();
		final Progress p = Progress.lines(new PrintWriter(s));
		p.stage("apply", "corrected 2 of 2 patches");
		p.warning("patch 7 is 320 x 240 px");
		assertEquals("corrected 2 of 2 patches\nwarning: patch 7 is 320 x 240 px\n", s.toString().replace(System
			.lineSeparator(), "\n"));
	}

	@Test
	void warningsOnlyPassesTheWarningsOn() {
		final List<String> seen = new ArrayList<>();
		final Progress all = (stage, message) -> seen.add(stage + ": " + message);
		final Progress w = all.warningsOnly();
		w.stage("apply", "fitted");
		w.warning("off by 0.2 px");
		assertEquals(java.util.Collections.singletonList("warning: off by 0.2 px"), seen);
	}

	@Test
	void stepsShowTheCountAndTheSecondsSinceTheStart() {
		final StringWriter s = new StringWriter();
		final Progress console = Progress.console(new PrintWriter(s));
		console.step("features", 3, 9, "tile 7: 120 features");
		final StringWriter l = new StringWriter();
		Progress.lines(new PrintWriter(l)).step("synth", 1, 4, "tile_r0_c0.tif written");
		assertTrue(s.toString().matches("\\[features 3/9, \\d+\\.\\d s\\] tile 7: 120 features\\R"), s.toString());
		assertTrue(l.toString().matches("1/4, \\d+\\.\\d s: tile_r0_c0.tif written\\R"), l.toString());
		final List<String> seen = new ArrayList<>();
		((Progress) (stage, message) -> seen.add(stage + ": " + message)).step("undistort", 2, 5, "t.tif");
		assertEquals(java.util.Collections.singletonList("undistort: 2/5 t.tif"), seen, "the default");
	}

	@Test
	void warningsOnlyKeepsTheStopRequest() {
		final Progress stopped = new Progress() {

			@Override
			public void stage(final String stage, final String message) {}

			@Override
			public boolean cancelled() {
				return true;
			}
		};
		assertTrue(stopped.warningsOnly().cancelled());
		assertFalse(Progress.NONE.cancelled());
	}
}
