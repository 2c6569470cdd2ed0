package org.overlaplens.fiji;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.Collections;
import java.util.LinkedHashSet;
import java.util.Set;

import org.junit.jupiter.api.Test;
import org.overlaplens.OverlapLensException;

/** The parts of {@link MacroAbort} that need no running macro (ImageJMacroTest runs the rest in real ImageJ). */
class MacroAbortTest {

	private static final Set<String> PARAMETERS = new LinkedHashSet<>(Arrays.asList("project", "out", "model",
		"offsetTolerance", "upsample", "sweepDx"));

	@Test
	void keysOfAMacroOptionsString() {
		assertEquals(Arrays.asList("project", "out", "model", "upsample", "offsettolerance", "sweepdx"), MacroAbort.keys(
			"project=[/data/my project.xml] out=[/a b=c] model=brown upsample offsetTolerance=50 sweepdx=[] "));
		assertEquals(Collections.singletonList("upsample"), MacroAbort.bareKeys("model=brown upsample out=[x y]"));
		assertEquals(Collections.emptyList(), MacroAbort.keys("  "));
		assertEquals(Collections.emptyList(), MacroAbort.keys(null));
		// an unclosed bracket takes the rest, as ImageJ reads it
		assertEquals(Arrays.asList("project"), MacroAbort.keys("project=[/data/x out=y"));
	}

	@Test
	void anUnknownKeyIsRefusedNamingIt() {
		MacroAbort.checkKeys("project=[p.xml] out=[o] model=brown offsettolerance=50 upsample=true", PARAMETERS);
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> MacroAbort.checkKeys(
			"project=[p.xml] modle=brown", PARAMETERS));
		assertEquals(OverlapLensException.Kind.BAD_OPTION, e.kind());
		assertTrue(e.getMessage().startsWith("modle: no such option of this command (one of: model, offsettolerance, " +
			"out, project, sweepdx, upsample)"), e.getMessage());
	}

	@Test
	void aBareKeyIsRefusedBecauseTheLegacyLayerWouldIgnoreIt() {
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> MacroAbort.checkKeys(
			"project=[p.xml] upsample", PARAMETERS));
		assertTrue(e.getMessage().startsWith("upsample: give it a value, upsample=true or upsample=false"), e
			.getMessage());
	}

	@Test
	void batchIsTheExactArgument() {
		assertTrue(MacroAbort.startedForBatch("net.imagej.launcher.ClassLauncher -ijjarpath jars net.imagej.Main " +
			"-batch /data/estimate.ijm /data/p.xml,/data/out"));
		assertTrue(MacroAbort.startedForBatch("Driver -macro m.ijm arg -batch"));
		assertFalse(MacroAbort.startedForBatch("net.imagej.Main -batch-no-exit m.ijm"));
		assertFalse(MacroAbort.startedForBatch("net.imagej.Main -macro m.ijm"));
		assertFalse(MacroAbort.startedForBatch("org.apache.maven.surefire.booter.ForkedBooter /tmp/x"));
		assertFalse(MacroAbort.startedForBatch(null));
	}

	/** No macro runs in this JVM: nothing to abort, and a failed command must not exit the JVM. */
	@Test
	void withoutAMacroNothingIsAbortedOrExited() {
		assertFalse(MacroAbort.macroRunning());
		assertNull(MacroAbort.macroOptions());
		MacroAbort.abortCallingMacro("a message", true); // returns: the test goes on
	}
}
