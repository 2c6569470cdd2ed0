package org.overlaplens.pipeline;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;

import org.overlaplens.OverlapLensException;
import org.overlaplens.trakem2.TrakEM2Patch;

import com.code_intelligence.jazzer.junit.FuzzTest;

/**
 * Arbitrary bytes as estimate's, undistort's and apply's input file (MontageInput: render tile specs in all three
 * forms - an array, render's resolved tiles, tileSpecs with transformSpecs - or TrakEM2 XML): either tiles with
 * positive sizes and finite placements, or an OverlapLensException - never another exception. The normal test
 * run replays the seed corpus in src/test/resources/.../MontageInputFuzzTestInputs; fuzz for real with
 * {@code JAZZER_FUZZ=1 mvn -B test -Dtest=MontageInputFuzzTest}.
 */
class MontageInputFuzzTest {

	private static final Path DIR;

	static {
		try {
			DIR = Files.createTempDirectory("overlaplens-montage-fuzz");
		}
		catch (final IOException e) {
			throw new UncheckedIOException(e);
		}
		DIR.toFile().deleteOnExit();
	}

	@FuzzTest(maxDuration = "60s")
	void read(final byte[] data) throws IOException {
		final Path file = DIR.resolve("fuzz.json");
		Files.write(file, data);
		final MontageInput in;
		try {
			in = MontageInput.read(file);
		}
		catch (final OverlapLensException expected) {
			return; // a clean refusal
		}
		for (final TrakEM2Patch p : in.project.patches()) {
			if (!(p.oWidth > 0 && p.oHeight > 0)) throw new AssertionError("patch " + p.oid + " is " + p.oWidth + " x " +
				p.oHeight);
			for (final double v : p.affine()) if (!Double.isFinite(v)) throw new AssertionError("patch " + p.oid +
				" has a non-finite placement");
		}
	}
}
