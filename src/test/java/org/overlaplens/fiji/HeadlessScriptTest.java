package org.overlaplens.fiji;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.File;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.TimeUnit;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * scripts/headless.sh against a stand-in for the Fiji launcher (a headless Fiji exits 0 whatever the command
 * did): the script itself must tell success from failure by the files the commands leave.
 */
class HeadlessScriptTest {

	/** Plays a headless Fiji: writes what the command would leave, as $FAKE says, and records its arguments. */
	private static final String FAKE_FIJI = String.join("\n", "#!/usr/bin/env bash",
		"printf '%s\\n' \"$4\" \"$5\" >> \"$FAKE_LOG\"", "case \"$4\" in",
		"Estimate*) case \"$FAKE\" in", "  ok) echo '{\"verdict\": {\"decision\": \"apply\"}}' > \"$FAKE_OUT/result.json\"",
		"    echo '<trakem2/>' > \"$FAKE_OUT/corrected.xml\" ;;",
		"  nocorrected) echo '{\"verdict\": {\"decision\": \"apply\"}}' > \"$FAKE_OUT/result.json\" ;;",
		"  error) echo 'estimate failed: p.xml: not a TrakEM2 project' > \"$FAKE_OUT/error.txt\" ;;",
		"  *) echo '[ERROR] Overlap Lens: folds must be 2..100, not 1' ;;", "  esac ;;",
		"esac", "exit 0", "");

	private static final class Run {
		int status;
		String stdout, stderr, log;
	}

	private static Run run(final Path dir, final String mode, final String... extra) throws Exception {
		assumeTrue(new File("/bin/bash").canExecute() || new File("/usr/bin/bash").canExecute(), "needs bash");
		final Path fiji = dir.resolve("ImageJ-fake");
		Files.write(fiji, FAKE_FIJI.getBytes(StandardCharsets.UTF_8));
		assertTrue(fiji.toFile().setExecutable(true));
		final Path project = dir.resolve("p.xml"), out = dir.resolve("lens");
		if (!Files.exists(project)) Files.write(project, "<trakem2/>".getBytes(StandardCharsets.UTF_8));
		Files.createDirectories(out);
		final List<String> cmd = new java.util.ArrayList<>(Arrays.asList("bash", Path.of("scripts", "headless.sh")
			.toAbsolutePath().toString(), fiji.toString(), project.toString(), out.toString()));
		cmd.addAll(Arrays.asList(extra));
		final ProcessBuilder pb = new ProcessBuilder(cmd);
		final Path log = dir.resolve("fiji-args.txt"), o = dir.resolve("stdout.txt"), e = dir.resolve("stderr.txt");
		Files.deleteIfExists(log);
		pb.environment().put("FAKE", mode);
		pb.environment().put("FAKE_LOG", log.toString());
		pb.environment().put("FAKE_OUT", out.toString());
		pb.redirectOutput(o.toFile()).redirectError(e.toFile());
		final Process p = pb.start();
		assertTrue(p.waitFor(60, TimeUnit.SECONDS), "finished");
		final Run r = new Run();
		r.status = p.exitValue();
		r.stdout = new String(Files.readAllBytes(o), StandardCharsets.UTF_8);
		r.stderr = new String(Files.readAllBytes(e), StandardCharsets.UTF_8);
		r.log = Files.exists(log) ? new String(Files.readAllBytes(log), StandardCharsets.UTF_8) : "";
		return r;
	}

	@Test
	void successRunsEstimateOnlyWithEveryParameterAndExitsZero(@TempDir final Path dir) throws Exception {
		final Run r = run(dir, "ok", "tiles=0,1,2,3", "threads=2");
		assertEquals(0, r.status, r.stderr);
		assertTrue(r.stdout.contains("verdict: \"decision\": \"apply\""), r.stdout);
		assertTrue(r.stdout.contains("corrected project: " + dir.resolve("lens").resolve("corrected.xml")), r.stdout);
		final String estimate = r.log.split("\n")[1];
		for (final String p : new String[] { "project=\"" + dir.resolve("p.xml") + "\"", "out=\"" + dir.resolve("lens") +
			"\"", "tiles=\"0,1,2,3\"", "threads=\"2\"", "folds=\"5\"", "offsetTolerance=\"50\"", "sweepDx=\"\"" })
			assertTrue(estimate.contains(p), p + " in " + estimate);
		// estimate's own corrected.xml is the result: no second project from Apply beside it
		assertEquals(2, r.log.split("\n").length, r.log);
		assertFalse(r.log.contains("Apply Lens Correction"), r.log);
	}

	/** A failed estimate: exit 1 with the reason, also beside an earlier run's result.json. */
	@Test
	void aFailedEstimateExitsOneWithTheReasonEvenBesideAnEarlierResult(@TempDir final Path dir) throws Exception {
		final Path old = dir.resolve("lens").resolve("result.json");
		Files.createDirectories(old.getParent());
		Files.write(old, "{}".getBytes(StandardCharsets.UTF_8));
		Files.setLastModifiedTime(old, FileTime.fromMillis(System.currentTimeMillis() - 3_600_000));
		final Run bad = run(dir, "badoption");
		assertEquals(1, bad.status, bad.stdout);
		assertTrue(bad.stderr.contains("estimate failed: [ERROR] Overlap Lens: folds must be 2..100"), bad.stderr);

		final Run error = run(dir, "error");
		assertEquals(1, error.status);
		assertTrue(error.stderr.contains("estimate failed: estimate failed: p.xml: not a TrakEM2 project"), error.stderr);
	}

	@Test
	void aResultWithoutCorrectedXmlFailsAndUsageErrorsSixtyFour(@TempDir final Path dir) throws Exception {
		final Run r = run(dir, "nocorrected");
		assertEquals(1, r.status, r.stdout);
		assertTrue(r.stderr.contains("no corrected.xml"), r.stderr);
		assertEquals(64, run(dir, "ok", "fold=5").status, "a mistyped parameter is refused");
		final Run old = run(dir, "ok", dir.resolve("corrected.xml").toString());
		assertEquals(64, old.status, "the former corrected.xml argument is refused");
		assertTrue(old.stderr.contains("estimate writes out-dir/corrected.xml itself"), old.stderr);
		assertEquals("", old.log, "Fiji not started");
	}

	/** Without arguments: the whole usage text, ending with the exit statuses, not cut mid-sentence. */
	@Test
	void usageIsComplete(@TempDir final Path dir) throws Exception {
		assumeTrue(new File("/bin/bash").canExecute() || new File("/usr/bin/bash").canExecute(), "needs bash");
		final Path e = dir.resolve("stderr.txt");
		final Process p = new ProcessBuilder("bash", Path.of("scripts", "headless.sh").toAbsolutePath().toString())
			.redirectError(e.toFile()).redirectOutput(dir.resolve("stdout.txt").toFile()).start();
		assertTrue(p.waitFor(60, TimeUnit.SECONDS), "finished");
		assertEquals(64, p.exitValue());
		final String usage = new String(Files.readAllBytes(e), StandardCharsets.UTF_8).trim();
		assertTrue(usage.startsWith("Overlap Lens in a headless Fiji"), usage);
		assertTrue(usage.contains("corrected.xml (the project with the correction in every patch of the camera's tile size"), usage);
		assertTrue(usage.endsWith("1 estimate failed, 64 usage."), usage);
	}
}
