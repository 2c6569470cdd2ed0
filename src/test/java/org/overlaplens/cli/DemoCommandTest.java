package org.overlaplens.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.util.Json;

/** The README's main job: demo builds a montage, estimates it, says where the report is and, last, the verdict. */
class DemoCommandTest {

	@Test
	void estimatesTheEmbeddedMontageAndPrintsTheVerdictLast(@TempDir final Path dir) throws Exception {
		final Path out = dir.resolve("demo");
		final EstimateCommandTest.Outcome r = EstimateCommandTest.run("demo", "--out", out.toString(), "--threads", "2");
		assertEquals(0, r.rc, r.err);
		assertTrue(Files.isRegularFile(out.resolve("estimate").resolve("report.html")));
		assertTrue(r.out.contains("report: " + out.resolve("estimate").resolve("report.html").toAbsolutePath()), r.out);
		@SuppressWarnings("unchecked")
		final Map<String, Object> verdict = (Map<String, Object>) ((Map<String, Object>) Json.parse(new String(Files
			.readAllBytes(out.resolve("estimate").resolve("result.json")), StandardCharsets.UTF_8))).get("verdict");
		// the demo's montage has a clear distortion: the verdict must be to apply it
		assertEquals("apply", verdict.get("decision"));
		final String[] lines = r.out.trim().split("\n");
		final String last = lines[lines.length - 1].startsWith("  next step: ") ? lines[lines.length - 2] :
			lines[lines.length - 1];
		assertTrue(last.startsWith("verdict: apply ("), r.out);
	}
}
