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

	/** Layer z's matches, sizes and placements ("z/oid" ids) of the model truth, into the pooled collections. */
	private static void layer(final String z, final RadialDivisionModel truth, final int seed, final List<PointMatch> m,
		final Map<String, int[]> sizes, final Map<String, double[]> initial)
	{
		final SyntheticMatches s = SyntheticMatches.report(truth.width);
		for (final PointMatch p : s.matches(truth, 1000, 0.3, 0.0, seed))
			m.add(new PointMatch(z + "/" + p.tileA, p.xa, p.ya, z + "/" + p.tileB, p.xb, p.yb));
		for (final Map.Entry<String, double[]> e : s.perturbedOffsets(3, seed + 1).entrySet()) {
			initial.put(z + "/" + e.getKey(), e.getValue());
			sizes.put(z + "/" + e.getKey(), new int[] { truth.width, truth.height });
		}
	}

	/** Each layer's own fit, as estimate --layer Z gives it. */
	private static List<LensFit> ownFits(final List<String> zs, final List<PointMatch> m, final Map<String, int[]> sizes,
		final Map<String, double[]> initial, final EstimateOptions o)
	{
		final List<LensFit> fits = new ArrayList<>();
		for (final String z : zs) {
			final List<PointMatch> lm = new ArrayList<>();
			for (final PointMatch p : m) if (p.tileA.startsWith(z + "/")) lm.add(p);
			final Map<String, int[]> ls = new LinkedHashMap<>();
			final Map<String, double[]> li = new LinkedHashMap<>();
			for (final String id : sizes.keySet()) if (id.startsWith(z + "/")) {
				ls.put(id, sizes.get(id));
				li.put(id, initial.get(id));
			}
			fits.add(new TileSet(ls, li, z + "/T0", Collections.<String> emptyList()).fit(lm, o.fitOptions()));
		}
		return fits;
	}

	/**
	 * issue 27: a layer whose lens differs is left out of the pool (it pulled the pooled K by several standard
	 * errors); when every layer differs the pooled verdict is not "apply".
	 */
	@Test
	@SuppressWarnings("unchecked")
	void aDifferingLayerIsLeftOutOfThePool() throws Exception {
		final int w = 2048;
		final double k = 3e-9;
		final RadialDivisionModel same = RadialDivisionModel.division(w, w, k, 1060, 990),
			moved = RadialDivisionModel.division(w, w, 2 * k, 1000, 1040);
		final List<PointMatch> m = new ArrayList<>();
		final Map<String, int[]> sizes = new LinkedHashMap<>();
		final Map<String, double[]> initial = new LinkedHashMap<>();
		layer("0", same, 11, m, sizes, initial);
		layer("1", same, 21, m, sizes, initial);
		layer("2", moved, 31, m, sizes, initial);
		final EstimateOptions o = new EstimateOptions();
		o.project = dir.resolve("project.xml");
		o.fit.model = org.overlaplens.fit.ModelChoice.DIVISION;
		final List<String> zs = java.util.Arrays.asList("0", "1", "2");
		final List<Double> z = java.util.Arrays.asList(0.0, 1.0, 2.0);
		final List<LensFit> own = ownFits(zs, m, sizes, initial, o);
		final LensFit all = PooledFit.run(m, sizes, initial, "0/T0", java.util.Arrays.asList("1/T0", "2/T0"), o, dir
			.resolve("all"), new LinkedHashMap<>());
		assertTrue(Math.abs(all.modelValues[0] - k) > 4 * all.modelStandardErrors[0], "the differing layer pulls K: " +
			all.modelValues[0]);
		final LensByLayer byLayer = PooledFit.run(m, sizes, initial, "0/T0", java.util.Arrays.asList("1/T0", "2/T0"), o,
			dir, new LinkedHashMap<>(), z, own);
		assertEquals(Collections.singletonList(2.0), byLayer.differing());
		assertEquals(k, byLayer.pooled.modelValues[0], 4 * byLayer.pooled.modelStandardErrors[0], "K of layers 0 and 1");
		final Map<String, Object> r = (Map<String, Object>) Json.parse(new String(Files.readAllBytes(dir.resolve(
			"result.json")), StandardCharsets.UTF_8));
		assertEquals(Collections.singletonList(2.0), r.get("layers_left_out"));
		assertEquals(Collections.singletonList(2.0), r.get("layers_differing"));
		assertTrue(r.get("warnings").toString().contains("layers z=2 differ from the others and are left out"), r.get(
			"warnings").toString());
		assertEquals(m.stream().filter(p -> !p.tileA.startsWith("2/")).count(), MatchesCsv.read(dir.resolve(
			"matches.csv")).size(), "the pooled layers' matches");

		// two layers that differ: neither can be left out, and the verdict says the pool stands for none
		final List<PointMatch> m2 = new ArrayList<>();
		final Map<String, int[]> sizes2 = new LinkedHashMap<>();
		final Map<String, double[]> initial2 = new LinkedHashMap<>();
		layer("0", same, 11, m2, sizes2, initial2);
		layer("1", moved, 31, m2, sizes2, initial2);
		final Path two = dir.resolve("two");
		final LensByLayer both = PooledFit.run(m2, sizes2, initial2, "0/T0", Collections.singletonList("1/T0"), o, two,
			new LinkedHashMap<>(), java.util.Arrays.asList(0.0, 1.0), ownFits(java.util.Arrays.asList("0", "1"), m2,
				sizes2, initial2, o));
		assertEquals(java.util.Arrays.asList(0.0, 1.0), both.differing());
		final Map<String, Object> r2 = (Map<String, Object>) Json.parse(new String(Files.readAllBytes(two.resolve(
			"result.json")), StandardCharsets.UTF_8));
		assertEquals("per_layer", ((Map<String, Object>) r2.get("verdict")).get("decision"));
		assertTrue(!r2.containsKey("layers_left_out"));
	}
}
