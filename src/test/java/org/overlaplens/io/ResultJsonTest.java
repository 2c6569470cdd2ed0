package org.overlaplens.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.overlaplens.fit.FitOptions;
import org.overlaplens.fit.LensEstimator;
import org.overlaplens.fit.LensFit;
import org.overlaplens.fit.SyntheticMatches;
import org.overlaplens.util.Json;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.ModelJson;
import org.overlaplens.model.RadialDivisionModel;

class ResultJsonTest {

	@SuppressWarnings("unchecked")
	@Test
	void requiredKeysOfTheCliSpec() throws Exception {
		final SyntheticMatches s = SyntheticMatches.report(1024);
		final RadialDivisionModel truth = RadialDivisionModel.division(1024, 1024, 1e-8, 520, 500);
		final List<PointMatch> m = s.matches(truth, 1500, 0.3, 0.02, 3);
		final LensFit f = LensEstimator.estimate(m, s.sizes, s.perturbedOffsets(2, 4), "T0", FitOptions.reportMethod());
		final Map<String, Object> nl = new LinkedHashMap<>();
		nl.put("class", "lenscorrection.NonLinearTransform");
		nl.put("data", "5 5 ...");
		nl.put("max_fit_error_px", 0.01);
		final Map<String, Object> root = (Map<String, Object>) Json.parse(Json.write(ResultJson.build(f, nl)));
		final Map<String, Object> model = (Map<String, Object>) root.get("model");
		assertEquals("division", model.get("type"));
		assertEquals(f.modelValues[0], (Double) model.get("K"), 0);
		assertEquals(2, ((List<?>) model.get("center")).size());
		assertEquals(List.of(1024.0, 1024.0), model.get("tile_size"));
		final Map<String, Object> se = (Map<String, Object>) model.get("standard_error");
		assertTrue((Double) se.get("K") > 0);
		assertEquals(2, ((List<?>) se.get("center")).size());
		final Map<String, Object> off = (Map<String, Object>) root.get("offsets");
		assertEquals(s.ids, new java.util.ArrayList<>(off.keySet()));
		final Map<String, Object> res = (Map<String, Object>) root.get("residual_px");
		for (final String k : new String[] { "before", "after" }) {
			final Map<String, Object> st = (Map<String, Object>) res.get(k);
			for (final String q : new String[] { "rms", "median", "p95", "max" }) assertTrue(st.get(q) instanceof Double);
		}
		assertTrue(((Map<String, Object>) res.get("heldout_after")).get("rms") instanceof Double);
		final Map<String, Object> cu = (Map<String, Object>) root.get("correction_uncertainty_px");
		assertEquals(f.correctionUncertainty.rms, (Double) cu.get("rms"), 0);
		assertTrue((Double) cu.get("max") >= (Double) cu.get("rms") && (Double) cu.get("rms") > 0, cu.toString());
		assertEquals(List.of(41.0, 41.0), cu.get("grid"));
		final Map<String, Object> mt = (Map<String, Object>) root.get("matches");
		assertEquals((double) m.size(), mt.get("total"));
		assertEquals((double) f.inliers, mt.get("inliers"));
		assertEquals(nl, root.get("nonlinear_transform"));
		// the model object reads back
		final double[] a = new double[2], b = new double[2];
		ModelJson.fromJson(model, "result.json").apply(3, 4, a);
		f.model.apply(3, 4, b);
		assertEquals(b[0], a[0], 1e-9);
		// no timings anywhere
		assertTrue(!Json.write(root).toLowerCase(java.util.Locale.ROOT).contains("time"));
	}
}
