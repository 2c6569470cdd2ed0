package org.overlaplens.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.overlaplens.OverlapLensException;
import org.overlaplens.util.Json;
import org.overlaplens.trakem2.NonLinearTransform;

class TransformSpecTest {

	static final Path CALIBRATIONS = Paths.get("..", "shared", "data", "render-lens-calibrations", "calibrations.json");

	@SuppressWarnings("unchecked")
	static List<Object> calibrationSpecs() throws Exception {
		Assumptions.assumeTrue(Files.isRegularFile(CALIBRATIONS), CALIBRATIONS +
			" is absent (a user's clone): skipping the round trip of render's real lens-correction specs");
		final Map<String, Object> root = (Map<String, Object>) Json.parse(new String(Files.readAllBytes(CALIBRATIONS),
			StandardCharsets.UTF_8));
		final List<Object> specs = new ArrayList<>();
		for (final Object c : (List<Object>) root.get("calibrations")) specs.add(((Map<String, Object>) c).get("content"));
		return specs;
	}

	@Test
	void theRealCalibrationSpecsAreWrittenBackIdentically() throws Exception {
		final List<Object> specs = calibrationSpecs();
		assertEquals(42, specs.size());
		int lens = 0;
		for (final Object original : specs) {
			final TransformSpec s = TransformSpec.parse(original, CALIBRATIONS, "calibration");
			assertTrue(s.isList());
			// the same JSON tree, and the same text when both are written
			assertEquals(original, s.toJson());
			assertEquals(Json.write(original), Json.write(s.toJson()));
			assertEquals(original, Json.parse(Json.write(s.toJson())));
			final List<TransformSpec> leaves = s.leaves(new HashMap<>(), CALIBRATIONS, "calibration");
			final TransformSpec first = leaves.get(0);
			assertEquals(TilePlacementSpec.MPICBG_LENS, first.className());
			assertTrue(TilePlacementSpec.isLensCorrection(first));
			// the data string is TrakEM2's: it parses, and our own spec of it carries it unchanged
			final NonLinearTransform t = NonLinearTransform.parse(first.dataString());
			assertEquals(5, t.degree());
			final TransformSpec ours = LensCorrectionSpec.of(first.dataString());
			assertEquals(first.dataString(), ours.dataString());
			assertEquals(first.className(), ours.className());
			for (int i = 1; i < leaves.size(); i++) assertTrue(TilePlacementSpec.isAffine(leaves.get(i)));
			lens++;
		}
		assertEquals(42, lens);
	}

	@Test
	void listsFlattenAndReferencesResolve() throws Exception {
		final Object json = Json.parse("{\"type\": \"list\", \"specList\": [{\"type\": \"ref\", \"refId\": \"lens\"}, " +
			"{\"type\": \"list\", \"specList\": [{\"className\": \"mpicbg.trakem2.transform.TranslationModel2D\", " +
			"\"dataString\": \"5 7\"}]}]}");
		final Map<String, TransformSpec> shared = new HashMap<>();
		shared.put("lens", TransformSpec.parse(Json.parse("{\"type\": \"ref\", \"refId\": \"lens2\"}"), "f", "t"));
		shared.put("lens2", LensCorrectionSpec.of("1 2 3"));
		final List<TransformSpec> leaves = TransformSpec.parse(json, "f", "t").leaves(shared, "f", "t");
		assertEquals(2, leaves.size());
		assertEquals("1 2 3", leaves.get(0).dataString());
		assertEquals("5 7", leaves.get(1).dataString());
	}

	@Test
	void badSpecsFailWithOneLineNamingTheFile() throws Exception {
		final OverlapLensException unresolved = assertThrows(OverlapLensException.class, () -> TransformSpec.parse(Json
			.parse("{\"type\": \"ref\", \"refId\": \"nowhere\"}"), "specs.json", "tile a").leaves(new HashMap<>(),
				"specs.json", "tile a"));
		assertTrue(unresolved.getMessage().startsWith("specs.json: tile a: references transform \"nowhere\""),
			unresolved.getMessage());
		final OverlapLensException cycle = assertThrows(OverlapLensException.class, () -> {
			final Map<String, TransformSpec> shared = new HashMap<>();
			shared.put("a", TransformSpec.parse(Json.parse("{\"type\": \"ref\", \"refId\": \"a\"}"), "f", "t"));
			shared.get("a").leaves(shared, "f", "t");
		});
		assertTrue(cycle.getMessage().contains("cycle"), cycle.getMessage());
		assertThrows(OverlapLensException.class, () -> TransformSpec.parse(Json.parse("{\"className\": \"x\"}"), "f", "t"));
		assertThrows(OverlapLensException.class, () -> TransformSpec.parse(Json.parse("{\"type\": \"list\"}"), "f", "t"));
		final OverlapLensException interpolated = assertThrows(OverlapLensException.class, () -> TransformSpec.parse(Json
			.parse("{\"type\": \"interpolated\"}"), "f", "t").leaves(new HashMap<>(), "f", "t"));
		assertTrue(interpolated.getMessage().contains("\"interpolated\" is not supported"), interpolated.getMessage());
	}
}
