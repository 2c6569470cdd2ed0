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
		"Estimate*) case \"$FAKE\" in", "  ok|applyfails) echo '{\"verdict\": {\"decision\": \"apply\"}}' > \"$FAKE_OUT/result.json\" ;;",
		"  error) echo 'estimate failed: p.xml: not a TrakEM2 project' > \"$FAKE_OUT/error.txt\" ;;",
		"  *) echo '[ERROR] Overlap Lens: folds must be 2..100, not 1' ;;", "  esac ;;",
		"Apply*) [ \"$FAKE\" = ok ] && echo '<trakem2/>' > \"$FAKE_CORRECTED\"", "  [ \"$FAKE\" = applyfails ] && echo '[ERROR] Overlap Lens: patch 5 already has a lens correction'",
		";;", "esac", "exit 0", "");

	private static final class Run {
		int status;
		String stdout, stderr, log;
	}

	private static Run run(final Path dir, final String mode, final String... extra) throws Exception {
		assumeTrue(new File("/bin/bash").canExecute() || new File("/usr/bin/bash").canExecute(), "needs bash");
		final Path fiji = dir.resolve("ImageJ-fake");
		Files.write(fiji, FAKE_FIJI.getBytes(StandardCharsets.UTF_8));
		assertTrue(fiji.toFile().setExecutable(true));
		final Path project = dir.resolve("p.xml"), out = dir.resolve("lens"), corrected = dir.resolve("corrected.xml");
		if (!Files.exists(project)) Files.write(project, "<trakem2/>".getBytes(StandardCharsets.UTF_8));
		Files.createDirectories(out);
		final List<String> cmd = new java.util.ArrayList<>(Arrays.asList("bash", Path.of("scripts", "headless.sh")
			.toAbsolutePath().toString(), fiji.toString(), project.toString(), out.toString(), corrected.toString()));
		cmd.addAll(Arrays.asList(extra));
		final ProcessBuilder pb = new ProcessBuilder(cmd);
		final Path log = dir.resolve("fiji-args.txt"), o = dir.resolve("stdout.txt"), e = dir.resolve("stderr.txt");
		Files.deleteIfExists(log);
		pb.environment().put("FAKE", mode);
		pb.environment().put("FAKE_LOG", log.toString());
		pb.environment().put("FAKE_OUT", out.toString());
		pb.environment().put("FAKE_CORRECTED", corrected.toString());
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
	void successRunsBothCommandsWithEveryParameterAndExitsZero(@TempDir final Path dir) throws Exception {
		final Run r = run(dir, "ok", "tiles=0,1,2,3", "threads=2");
		assertEquals(0, r.status, r.stderr);
		assertTrue(r.stdout.contains("verdict: \"decision\": \"apply\""), r.stdout);
		assertTrue(r.stdout.contains("corrected project: " + dir.resolve("corrected.xml")), r.stdout);
		final String estimate = r.log.split("\n")[1];
		for (final String p : new String[] { "project=\"" + dir.resolve("p.xml") + "\"", "out=\"" + dir.resolve("lens") +
			"\"", "tiles=\"0,1,2,3\"", "threads=\"2\"", "folds=\"5\"", "offsetTolerance=\"50\"", "sweepDx=\"\"" })
			assertTrue(estimate.contains(p), p + " in " + estimate);
		assertTrue(r.log.contains("Apply Lens Correction to TrakEM2 Project...") && r.log.contains("out=\"" + dir
			.resolve("corrected.xml") + "\""), r.log);
	}

	/** A failed estimate: exit 1 with the reason, and apply is never run (it would use a stale result). */
	@Test
	void aFailedEstimateExitsOneWithTheReasonEvenBesideAnEarlierResult(@TempDir final Path dir) throws Exception {
		final Path old = dir.resolve("lens").resolve("result.json");
		Files.createDirectories(old.getParent());
		Files.write(old, "{}".getBytes(StandardCharsets.UTF_8));
		Files.setLastModifiedTime(old, FileTime.fromMillis(System.currentTimeMillis() - 3_600_000));
		final Run bad = run(dir, "badoption");
		assertEquals(1, bad.status, bad.stdout);
		assertTrue(bad.stderr.contains("estimate failed: [ERROR] Overlap Lens: folds must be 2..100"), bad.stderr);
		assertFalse(bad.log.contains("Apply Lens Correction"), "apply not run on the earlier result.json");

		final Run error = run(dir, "error");
		assertEquals(1, error.status);
		assertTrue(error.stderr.contains("estimate failed: estimate failed: p.xml: not a TrakEM2 project"), error.stderr);
	}

	@Test
	void aFailedApplyExitsTwoAndUsageErrorsSixtyFour(@TempDir final Path dir) throws Exception {
		final Run r = run(dir, "applyfails");
		assertEquals(2, r.status, r.stdout);
		assertTrue(r.stderr.contains("apply failed: [ERROR] Overlap Lens: patch 5 already has a lens correction"), r.stderr);
		assertEquals(64, run(dir, "ok", "fold=5").status, "a mistyped parameter is refused");
	}
}
