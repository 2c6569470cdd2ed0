package org.overlaplens.model;

import java.nio.charset.StandardCharsets;
import java.util.Map;

import org.overlaplens.OverlapLensException;
import org.overlaplens.util.Json;

import com.code_intelligence.jazzer.junit.FuzzTest;

/**
 * result.json as apply reads it (Json, then ModelJson): a bad file is refused with Json.ParseException or
 * OverlapLensException, nothing else, and an accepted model evaluates. Seed corpus in
 * src/test/resources/.../ModelJsonFuzzTestInputs; fuzz for real with
 * {@code JAZZER_FUZZ=1 mvn -B test -Dtest=ModelJsonFuzzTest}.
 */
class ModelJsonFuzzTest {

	@SuppressWarnings("unchecked")
	@FuzzTest(maxDuration = "60s")
	void read(final byte[] data) {
		try {
			final Object root = Json.parse(new String(data, StandardCharsets.UTF_8));
			if (!(root instanceof Map) || !(((Map<String, Object>) root).get("model") instanceof Map)) return;
			final Map<String, Object> m = (Map<String, Object>) ((Map<String, Object>) root).get("model");
			final double[] out = new double[2];
			ModelJson.fromJson(m, "fuzz.json").apply(10, 20, out);
			final int[] size = ModelJson.tileSize(m, "fuzz.json");
			final LensModel lens = ModelJson.lensModel(m, "fuzz.json");
			lens.apply(size[0] / 2.0, size[1] / 2.0, out);
			lens.foldProblem();
		}
		catch (final Json.ParseException | OverlapLensException expected) {
			// a clean refusal
		}
	}
}
