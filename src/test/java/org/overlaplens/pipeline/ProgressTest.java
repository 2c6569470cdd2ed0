package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;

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
}
