package org.overlaplens.trakem2real;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.trakem2.NonLinearTransform;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2Project;
import org.overlaplens.trakem2.TrakEM2ProjectReader;
import org.overlaplens.util.Json;

/**
 * scripts/estimate_in_trakem2.groovy, installed as src/assembly/fiji.xml packages it, in real TrakEM2 with a real
 * Display under Xvfb (driver estimate_script.groovy): it estimates from the open project's front layer (a patch
 * moved in the display, not in the file), writes result.json and the report, applies with one undo step through
 * the apply script beside it, and refuses a layer whose patches already have a transform.
 */
class EstimateScriptInTrakEM2Test {

	@TempDir
	static Path dir;

	static Map<String, Object> answer, result;
	static Path montage, out;
	static String log;

	@BeforeAll
	@SuppressWarnings("unchecked")
	static void runTheScriptInTrakEM2() throws Exception {
		RealTrakEM2.assumeAvailable();
		RealTrakEM2.assumeXvfb();
		// TrakEM2 writes mipmaps beside the project: a copy of the shared montage
		montage = Files.createDirectories(dir.resolve("montage"));
		try (java.util.stream.Stream<Path> files = Files.list(SharedMontage.project().getParent())) {
			for (final Path f : (Iterable<Path>) files::iterator) Files.copy(f, montage.resolve(f.getFileName()));
		}
		out = dir.resolve("lens");
		final byte[] projectBytes = Files.readAllBytes(montage.resolve("project.xml"));
		final Path script = RealTrakEM2.installScripts(dir).get("scripts/estimate_in_trakem2.groovy");
		final RealTrakEM2.Run run = RealTrakEM2.run("estimate_script.groovy", dir, true, montage.resolve("project.xml")
			.toString(), script.toString(), out.toString());
		answer = run.answer;
		log = run.log;
		assertTrue(java.util.Arrays.equals(projectBytes, Files.readAllBytes(montage.resolve("project.xml"))),
			"the project file is not written");
		assertNull(answer.get("error"), log);
		result = (Map<String, Object>) Json.read(out.resolve("result.json"));
	}

	@SuppressWarnings("unchecked")
	static List<Map<String, Object>> state(final String key) {
		return (List<Map<String, Object>>) answer.get(key);
	}

	/** The layer's patches as open in TrakEM2 - image files and positions, the moved one where it was moved to. */
	@Test
	void estimatesFromTheOpenLayerWithoutASavedProject() {
		assertEquals("ini.trakem2.display.Display", answer.get("front_display"));
		final TrakEM2Project written = TrakEM2ProjectReader.read(out.resolve("front_layer.xml"));
		final List<Map<String, Object>> before = state("before");
		assertEquals(before.size(), written.patches().size());
		for (int i = 0; i < before.size(); i++) {
			final TrakEM2Patch p = written.patches().get(i);
			assertEquals(before.get(i).get("title"), p.title);
			assertEquals(montage.resolve(p.title + ".tif").toAbsolutePath().normalize(), p.imagePath);
			assertEquals(((Number) before.get(i).get("x")).doubleValue(), p.affine()[4], 1e-9);
			assertEquals(((Number) before.get(i).get("y")).doubleValue(), p.affine()[5], 1e-9);
		}
		assertTrue(Files.isRegularFile(out.resolve("report.html")));
		assertTrue(log.contains("Overlap Lens: verdict \"apply\""), log);
	}

	/** The known field: the synthetic montage's K within 5% (the estimate's own tests hold it tighter). */
	@Test
	@SuppressWarnings("unchecked")
	void theEstimateFindsTheMontagesDistortion() {
		final Map<String, Object> model = (Map<String, Object>) result.get("model");
		assertEquals("division", model.get("type"));
		assertEquals(3e-7, ((Number) model.get("K")).doubleValue(), 0.05 * 3e-7);
		assertEquals("apply", ((Map<String, Object>) result.get("verdict")).get("decision"));
	}

	@Test
	@SuppressWarnings("unchecked")
	void appliesTheResultWithOneUndoStep() {
		final NonLinearTransform expected = NonLinearTransform.parse((String) ((Map<String, Object>) result.get(
			"nonlinear_transform")).get("data"));
		for (final Map<String, Object> p : state("after")) {
			final List<Map<String, Object>> cts = (List<Map<String, Object>>) p.get("cts");
			assertEquals(1, cts.size(), p.toString());
			assertEquals("lenscorrection.NonLinearTransform", cts.get(0).get("class"));
			assertEquals(expected, NonLinearTransform.parse((String) cts.get(0).get("data")));
		}
		assertEquals(Boolean.TRUE, answer.get("can_undo"));
		assertEquals(Boolean.TRUE, answer.get("undo"));
		assertEquals(state("before"), state("undone"));
	}

	@Test
	void refusesALayerWhosePatchesHaveATransform() {
		final String error = (String) answer.get("second_error");
		assertTrue(error != null && error.contains("has 0 patch(es) to estimate from"), error);
		assertTrue(log.contains("has a coordinate transform"), log);
	}
}
