package org.overlaplens.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.synth.MontageTruth;

class SynthCommandTest {

	static int run(final StringWriter out, final StringWriter err, final String... args) {
		return Main.run(args, new PrintWriter(out), new PrintWriter(err));
	}

	@Test
	void writesAMontageAndSaysSo(@TempDir final Path dir) {
		final StringWriter out = new StringWriter(), err = new StringWriter();
		final int rc = run(out, err, "synth", "--out", dir.toString(), "--tile", "128", "--layout", "3x1", "--k", "1e-7",
			"--center", "60,70", "--noise", "0.01", "--seed", "7", "--threads", "1");
		assertEquals(0, rc, err.toString());
		assertTrue(out.toString().startsWith("synth: wrote 3 tiles of 128x128"), out.toString());
		final MontageTruth t = org.overlaplens.io.TruthFile.read(dir.resolve("truth.json"));
		assertEquals(1e-7, t.k);
		assertEquals(60, t.centerX);
		assertEquals(70, t.centerY);
		assertEquals("3x1", t.layout());
		assertEquals(7, t.seed);
		assertTrue(Files.exists(dir.resolve("tile_r0_c2.tif")));
	}

	@Test
	void badInputIsOneLineAndExitOne(@TempDir final Path dir) {
		for (final String[] bad : new String[][] { { "--layout", "2by2" }, { "--center", "1" }, { "--bit-depth", "12" } }) {
			final StringWriter out = new StringWriter(), err = new StringWriter();
			final String[] args = new String[4 + bad.length];
			args[0] = "synth";
			args[1] = "--out";
			args[2] = dir.toString();
			args[3] = "--tile=64";
			System.arraycopy(bad, 0, args, 4, bad.length);
			assertEquals(1, run(out, err, args), String.join(" ", bad));
			assertEquals(1, err.toString().trim().split("\n").length, err.toString());
			assertTrue(err.toString().startsWith("overlap-lens synth: "), err.toString());
		}
		final StringWriter out = new StringWriter(), err = new StringWriter();
		assertEquals(0, run(out, err, "synth", "--help"));
		assertTrue(out.toString().contains("--offset-error"));
	}
}
