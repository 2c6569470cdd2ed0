package org.overlaplens.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;

import org.junit.jupiter.api.Test;

/** plan (issue 30 item 4) on the command line. */
class PlanCommandTest {

	@Test
	void printsOneRowPerAcquisition() {
		final EstimateCommandTest.Outcome r = EstimateCommandTest.run("plan", "--tile-size", "384,324", "--model",
			"division", "--tile-model", "translation", "--density", "3000");
		assertEquals(0, r.rc, r.err);
		final String[] lines = r.out.trim().split("\n");
		assertEquals(1 + org.overlaplens.pipeline.AcquisitionPlan.CHOICES.length, lines.length, r.out);
		assertTrue(lines[0].startsWith("acquisition"), lines[0]);
		assertTrue(lines[1].startsWith("2x2 @ 10%") && lines[1].contains("division"), lines[1]);
		assertTrue(r.out.contains("3x3 @ 50%"));
	}

	@Test
	void aPriorOfAnotherFrameIsOneLine() {
		final Path c = Paths.get("..", "shared", "data", "render-lens-calibrations", "calibrations.json");
		assumeTrue(Files.isRegularFile(c), "../shared's calibrations are absent");
		final EstimateCommandTest.Outcome r = EstimateCommandTest.run("plan", "--tile-size", "512,512", "--prior", c
			.toString());
		assertEquals(1, r.rc);
		assertTrue(r.err.contains(c + ": the prior's 2560x2160 frame does not fit the 512x512 px tiles"), r.err);
		assertFalse(r.err.trim().contains("\n"), r.err);
		final EstimateCommandTest.Outcome k = EstimateCommandTest.run("plan", "--tile-size", "512,512", "--k", "1e-8",
			"--prior", c.toString());
		assertEquals(1, k.rc);
	}
}
