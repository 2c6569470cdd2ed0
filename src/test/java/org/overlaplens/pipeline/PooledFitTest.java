package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;
import org.overlaplens.fit.LensFit;
import org.overlaplens.fit.SyntheticMatches;
import org.overlaplens.util.Json;
import org.overlaplens.io.MatchesCsv;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.RadialDivisionModel;

/** One model over two montages (layers) that no match links, each with its own fixed tile. */
class PooledFitTest {

	@TempDir
	Path dir;

	@Test
	@SuppressWarnings("unchecked")
	void fitsBothLayersAndWritesResultAndMatches() throws Exception {
		final int w = 2048;
		final SyntheticMatches s = SyntheticMatches.report(w);
		final double k = 3e-9;
		final RadialDivisionModel truth = RadialDivisionModel.division(w, w, k, 1060, 990);
		final List<PointMatch> m = new ArrayList<>();
		final Map<String, int[]> sizes = new LinkedHashMap<>();
		final Map<String, double[]> initial = new LinkedHashMap<>();
		for (final String z : new String[] { "0", "1" }) {
			for (final PointMatch p : s.matches(truth, 1000, 0.3, 0.0, z.equals("0") ? 11 : 13))
				m.add(new PointMatch(z + "/" + p.tileA, p.xa, p.ya, z + "/" + p.tileB, p.xb, p.yb));
			for (final Map.Entry<String, double[]> e : s.perturbedOffsets(3, z.equals("0") ? 12 : 14).entrySet()) {
				initial.put(z + "/" + e.getKey(), e.getValue());
				sizes.put(z + "/" + e.getKey(), new int[] { w, w });
			}
		}
		final EstimateOptions o = new EstimateOptions();
		o.project = dir.resolve("project.xml");
		final Map<String, Object> extra = new LinkedHashMap<>();
		extra.put("layers", Collections.singletonList("both"));
		final LensFit fit = PooledFit.run(m, sizes, initial, "0/T0", Collections.singletonList("1/T0"), o, dir, extra);
		assertEquals(k, fit.modelValues[0], 4 * fit.modelStandardErrors[0], "K");
		assertEquals(m.size(), MatchesCsv.read(dir.resolve("matches.csv")).size());
		final Map<String, Object> r = (Map<String, Object>) Json.parse(new String(Files.readAllBytes(dir.resolve(
			"result.json")), StandardCharsets.UTF_8));
		assertEquals(fit.modelValues[0], ((Number) ((Map<String, Object>) r.get("model")).get("K")).doubleValue(), 0);
		assertTrue(r.containsKey("layers") && r.containsKey("options"), r.keySet().toString());
		assertTrue(Json.write(r).contains("NonLinearTransform"), "the TrakEM2 transform for apply");
		// without the second layer's fixed tile its tiles cannot be placed: said, naming the project
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> PooledFit.run(m, sizes, initial,
			"0/T0", Collections.<String> emptyList(), o, dir.resolve("x"), extra));
		assertTrue(e.getMessage().contains("project.xml") && e.getMessage().contains("1/"), e.getMessage());
	}
}
