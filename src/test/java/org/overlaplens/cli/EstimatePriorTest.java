package org.overlaplens.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.pipeline.SynthPipeline;
import org.overlaplens.util.Json;

/** estimate / fit --prior (issue 30) on the command line: an earlier result.json as the prior of the same camera. */
class EstimatePriorTest {

	@TempDir
	static Path shared;
	static Path project, first;

	@BeforeAll
	static void synthAndEstimate() throws Exception {
		final SynthPipeline.Options o = new SynthPipeline.Options();
		o.out = shared.resolve("m");
		o.tile = 512;
		o.threads = 2;
		project = SynthPipeline.run(o).folder.resolve(SynthPipeline.PROJECT);
		first = shared.resolve("first");
		assertEquals(0, EstimateCommandTest.run("estimate", project.toString(), "--out", first.toString()).rc);
	}

	@SuppressWarnings("unchecked")
	static Map<String, Object> result(final Path out) throws Exception {
		return (Map<String, Object>) Json.parse(new String(Files.readAllBytes(out.resolve("result.json")),
			StandardCharsets.UTF_8));
	}

	@Test
	@SuppressWarnings("unchecked")
	void anEarlierResultOfTheSameCameraHolds(@TempDir final Path dir) throws Exception {
		final Path out = dir.resolve("again");
		final EstimateCommandTest.Outcome r = EstimateCommandTest.run("estimate", project.toString(), "--out", out
			.toString(), "--prior", first.resolve("result.json").toString());
		assertEquals(0, r.rc, r.err);
		assertTrue(r.out.contains("verdict: prior_holds"), r.out);
		final Map<String, Object> res = result(out);
		final Map<String, Object> prior = (Map<String, Object>) res.get("prior");
		assertEquals("result", prior.get("kind"));
		assertTrue(((Number) prior.get("deviation_max_px")).doubleValue() < 0.1, prior.toString());
		assertEquals("prior_holds", ((Map<String, Object>) res.get("verdict")).get("decision"));
		assertTrue(Files.isRegularFile(out.resolve("corrected.xml")));
		// fit on the matches takes the same option
		final EstimateCommandTest.Outcome f = EstimateCommandTest.run("fit", first.resolve("matches.csv").toString(),
			"--tile-size", "512,512", "--out", dir.resolve("fit").toString(), "--prior", first.resolve("result.json")
				.toString());
		assertEquals(0, f.rc, f.err);
		assertTrue(f.out.contains("verdict: prior_"), f.out);
	}

	@Test
	void aPriorThatIsNoCalibrationIsOneLine(@TempDir final Path dir) throws Exception {
		final Path bad = dir.resolve("lens.txt");
		Files.write(bad, "12 x".getBytes(StandardCharsets.UTF_8));
		final EstimateCommandTest.Outcome r = EstimateCommandTest.run("estimate", project.toString(), "--out", dir
			.resolve("o").toString(), "--prior", bad.toString());
		assertEquals(1, r.rc);
		assertTrue(r.err.trim().contains(bad + ": neither a result.json"), r.err);
		assertFalse(r.err.trim().contains("\n"), r.err);
		assertFalse(Files.exists(dir.resolve("o").resolve("result.json")));
	}
}
