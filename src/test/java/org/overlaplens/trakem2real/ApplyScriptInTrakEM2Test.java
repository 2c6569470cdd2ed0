package org.overlaplens.trakem2real;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.stream.Collectors;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.trakem2.NonLinearTransform;
import org.overlaplens.util.Json;

/**
 * The shipped scripts/apply_result_in_trakem2.groovy, installed as src/assembly/fiji.xml packages it, run in real
 * TrakEM2 with a real Display under Xvfb (driver apply_script.groovy), its parameters bound as Fiji binds them:
 * apply, refuse, replace, append, one undo step; a linked patch skipped; mipmaps regenerated. One patch starts with
 * a translation as its coordinate transform, so replace and append must keep it first.
 */
class ApplyScriptInTrakEM2Test {

	@TempDir
	static Path dir;

	static Map<String, Object> answer;
	static String log, data1, data2;
	static List<Map<String, Object>> steps;

	@BeforeAll
	@SuppressWarnings("unchecked")
	static void runTheScriptInTrakEM2() throws Exception {
		RealTrakEM2.assumeAvailable();
		RealTrakEM2.assumeXvfb();
		// TrakEM2 writes mipmaps beside the project: a copy of the shared montage
		final Path montage = Files.createDirectories(dir.resolve("montage")), lens1 = SharedMontage.lens(), lens2 = dir
			.resolve("lens2");
		try (java.util.stream.Stream<Path> files = Files.list(SharedMontage.project().getParent())) {
			for (final Path f : (Iterable<Path>) files::iterator) Files.copy(f, montage.resolve(f.getFileName()));
		}
		// a second model (another degree of the NonLinearTransform), so that "replace" is seen to swap it
		SharedMontage.cli("estimate", "--out=" + lens2, "--threads=2", "--degree=3", montage.resolve(
			"project.xml").toString());
		data1 = data(lens1);
		data2 = data(lens2);
		assertNotEquals(data1, data2);
		final Path script = RealTrakEM2.installScripts(dir).get("scripts/apply_result_in_trakem2.groovy");
		final byte[] projectBytes = Files.readAllBytes(montage.resolve("project.xml"));
		final RealTrakEM2.Run run = RealTrakEM2.run("apply_script.groovy", dir, true, montage.resolve("project.xml")
			.toString(), lens1.resolve("result.json").toString(), lens2.resolve("result.json").toString(), script.toString());
		answer = run.answer;
		log = run.log;
		steps = (List<Map<String, Object>>) answer.get("steps");
		assertTrue(java.util.Arrays.equals(projectBytes, Files.readAllBytes(montage.resolve("project.xml"))),
			"the script does not write the project file");
	}

	@SuppressWarnings("unchecked")
	static String data(final Path lens) {
		final Map<String, Object> r = (Map<String, Object>) Json.read(lens.resolve("result.json"));
		return (String) ((Map<String, Object>) r.get("nonlinear_transform")).get("data");
	}

	static Map<String, Object> step(final String name) {
		return steps.stream().filter(s -> s.get("name").equals(name)).findFirst().orElseThrow();
	}

	/** Per patch, the transforms as "class:data" with each lens correction named by its result (1 or 2). */
	@SuppressWarnings("unchecked")
	static List<String> transforms(final String step) {
		return ((List<Map<String, Object>>) step(step).get("state")).stream().map(p -> ((List<Map<String, Object>>) p.get(
			"cts")).stream().map(ct -> {
				final String cls = (String) ct.get("class"), d = (String) ct.get("data");
				if (!cls.equals("lenscorrection.NonLinearTransform")) return cls.substring(cls.lastIndexOf('.') + 1);
				final NonLinearTransform t = NonLinearTransform.parse(d);
				return t.equals(NonLinearTransform.parse(data1)) ? "lens1" : t.equals(NonLinearTransform.parse(data2)) ? "lens2"
					: "another lens";
			}).collect(Collectors.joining(","))).collect(Collectors.toList());
	}

	@Test
	void runsWithARealFrontDisplay() {
		assertEquals("ini.trakem2.display.Display", answer.get("front_display"));
		assertEquals(List.of("", "TranslationModel2D", "", ""), transforms("start"));
	}

	@Test
	void appliesToEveryPatchButTheLinkedOneAndKeepsAnExistingTransformFirst() {
		assertNull(step("first").get("error"));
		assertEquals(List.of("lens1", "TranslationModel2D,lens1", "lens1", ""), transforms("first"));
		assertTrue(log.contains("Overlap Lens: corrected 3 patches"), log);
		assertTrue(log.contains("skipped 1 linked patches") && log.contains("#" + ((List<?>) answer.get("oids")).get(3)),
			"the linked patch is named: " + log);
	}

	@Test
	void refusesAPatchWithALensCorrectionAndChangesNothing() {
		final String error = (String) step("refuse again").get("error");
		assertTrue(error != null && error.contains("3 patches already have a lens correction") && error.contains(
			"nothing was changed"), error);
		assertEquals(step("first").get("state"), step("refuse again").get("state"));
		assertEquals(List.of(), step("refuse again").get("mipmaps_changed"));
	}

	@Test
	void replaceSwapsTheLensCorrectionAndAppendAddsAfterIt() {
		assertNull(step("replace").get("error"));
		assertEquals(List.of("lens2", "TranslationModel2D,lens2", "lens2", ""), transforms("replace"));
		assertNull(step("append").get("error"));
		assertEquals(List.of("lens2,lens1", "TranslationModel2D,lens2,lens1", "lens2,lens1", ""), transforms("append"));
	}

	@Test
	void oneUndoStepTakesTheLastApplyBack() {
		assertEquals(Boolean.TRUE, step("append").get("can_undo"));
		assertEquals(Boolean.TRUE, answer.get("undo"));
		assertEquals(step("replace").get("state"), step("undo").get("state"));
	}

	/** Each run that changed transforms rewrote the mipmaps of the corrected patches, all levels, and no others. */
	@Test
	@SuppressWarnings("unchecked")
	void mipmapsOfTheCorrectedPatchesAreRegenerated() {
		final List<String> oids = (List<String>) answer.get("oids");
		for (final String name : List.of("first", "replace", "append")) {
			final List<String> changed = (List<String>) step(name).get("mipmaps_changed");
			for (final String oid : oids.subList(0, 3))
				assertTrue(changed.stream().filter(f -> f.contains("/" + oid + ".")).count() >= 2, name + ": mipmaps of " +
					oid + " in " + changed);
			assertTrue(changed.stream().noneMatch(f -> f.contains("/" + oids.get(3) + ".")), name +
				": the linked patch's mipmaps are left: " + changed);
		}
	}
}
