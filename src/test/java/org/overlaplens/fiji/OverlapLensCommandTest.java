package org.overlaplens.fiji;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Set;
import java.util.prefs.Preferences;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.scijava.Context;
import org.scijava.prefs.PrefService;

class OverlapLensCommandTest {

	/**
	 * What the dialogs remember goes to java.util.prefs; the build points its user root into target/ (surefire's
	 * -Djava.util.prefs.userRoot, honoured by Java 17's FileSystemPreferences), so no test writes the preferences
	 * of the user who runs the build.
	 */
	@Test
	void rememberedValuesOfTestsStayUnderTarget() throws Exception {
		final String root = System.getProperty("java.util.prefs.userRoot");
		assertNotNull(root, "surefire sets java.util.prefs.userRoot");
		assertTrue(Path.of(root).toAbsolutePath().normalize().startsWith(Path.of("target").toAbsolutePath()), root);
		final Context context = new Context(PrefService.class);
		try {
			final String probe = "probe" + System.nanoTime();
			context.service(PrefService.class).put(OverlapLensCommandTest.class, probe, "1");
			Preferences.userRoot().flush();
			try (Stream<Path> files = Files.walk(Path.of(root))) {
				assertTrue(files.filter(f -> f.getFileName().toString().equals("prefs.xml")).anyMatch(f -> read(f)
					.contains(probe)), "written under " + root);
			}
			context.service(PrefService.class).clear(OverlapLensCommandTest.class);
		}
		finally {
			context.dispose();
		}
	}

	@Test
	void parameterNamesAreTheCommandsInputsNotItsServices() {
		final Set<String> names = new EstimateLensDistortionCommand().parameterNames();
		assertTrue(names.contains("offsetTolerance") && names.contains("out") && names.contains("sweepDx"), names
			.toString());
		for (final String service : new String[] { "status", "log", "tasks", "context" })
			assertFalse(names.contains(service), service);
	}

	/**
	 * SciJava remembers a macro's values before the command runs; a value the command refused must not be the
	 * next run's: after model=bogus, the next call without model would fail the same way.
	 */
	@Test
	void aRefusedValueIsNotRemembered() throws Exception {
		final Context context = new Context();
		try {
			final PrefService prefs = context.service(PrefService.class);
			prefs.clear(EstimateLensDistortionCommand.class);
			prefs.put(EstimateLensDistortionCommand.class, "model", "bogus"); // as the macro's preprocessing leaves it
			prefs.put(EstimateLensDistortionCommand.class, "folds", "3");
			final org.scijava.command.CommandModule m = context.service(org.scijava.command.CommandService.class).run(
				EstimateLensDistortionCommand.class, true, "project", new java.io.File("p.xml"), "out", new java.io.File(
					"target/never"), "model", "bogus").get();
			assertTrue(m.isCanceled() && m.getCancelReason().startsWith("model 'bogus'"), m.getCancelReason());
			org.junit.jupiter.api.Assertions.assertNull(prefs.get(EstimateLensDistortionCommand.class, "model"),
				"the refused model is forgotten");
			org.junit.jupiter.api.Assertions.assertEquals("3", prefs.get(EstimateLensDistortionCommand.class, "folds"),
				"the other remembered values stay");
			prefs.clear(EstimateLensDistortionCommand.class);
		}
		finally {
			context.dispose();
		}
	}

	private static String read(final Path f) {
		try {
			return new String(Files.readAllBytes(f), StandardCharsets.UTF_8);
		}
		catch (final java.io.IOException e) {
			return "";
		}
	}
}
