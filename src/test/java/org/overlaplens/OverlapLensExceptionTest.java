package org.overlaplens;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.overlaplens.fit.FitOptions;
import org.overlaplens.fit.LensEstimator;
import org.overlaplens.match.PointMatch;

class OverlapLensExceptionTest {

	@Test
	void theOldConstructorsAndFactoriesMakeInputErrors() {
		assertEquals(OverlapLensException.Kind.BAD_INPUT, new OverlapLensException("x").kind());
		assertEquals(OverlapLensException.Kind.BAD_INPUT, new OverlapLensException("x", new RuntimeException()).kind());
		final OverlapLensException f = OverlapLensException.inFile("a.csv", "no matches");
		assertEquals("a.csv: no matches", f.getMessage());
		assertEquals(OverlapLensException.Kind.BAD_INPUT, f.kind());
		assertEquals("a.xml:3: bad", OverlapLensException.atLine("a.xml", 3, "bad").getMessage());
	}

	@Test
	void aKindSurvivesNamingTheFile() {
		final OverlapLensException e = new OverlapLensException(OverlapLensException.Kind.NOT_CONVERGED, "did not");
		final OverlapLensException named = OverlapLensException.inFile(e.kind(), "p.xml", e.getMessage());
		assertEquals("p.xml: did not", named.getMessage());
		assertEquals(OverlapLensException.Kind.NOT_CONVERGED, named.kind());
		assertEquals(OverlapLensException.Kind.BAD_OPTION, OverlapLensException.badOption("--folds 1").kind());
	}

	@Test
	void theFitTagsAnOptionErrorAsOne() {
		final List<PointMatch> m = new ArrayList<>();
		// displacements that differ a little, as measured ones do
		for (int i = 0; i < 40; i++) m.add(new PointMatch("A", 900 + i, 10 + 20 * i, "B", i + 1e-3 * i * i, 12 + 20 * i -
			2e-3 * i));
		final Map<String, int[]> sizes = new LinkedHashMap<>();
		final Map<String, double[]> offsets = new LinkedHashMap<>();
		sizes.put("A", new int[] { 1000, 1000 });
		sizes.put("B", new int[] { 1000, 1000 });
		offsets.put("A", new double[] { 0, 0 });
		offsets.put("B", new double[] { 900, -2 });
		final FitOptions o = FitOptions.reportMethod();
		o.model = org.overlaplens.fit.ModelChoice.AUTO;
		o.objective = org.overlaplens.fit.Objective.PAPER;
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> LensEstimator.estimate(m, sizes,
			offsets, "A", o));
		assertEquals(OverlapLensException.Kind.BAD_OPTION, e.kind(), e.getMessage());
		// and a data problem as one of the input
		final FitOptions d = FitOptions.reportMethod();
		final OverlapLensException few = assertThrows(OverlapLensException.class, () -> LensEstimator.estimate(m
			.subList(0, 3), sizes, offsets, "A", d));
		assertEquals(OverlapLensException.Kind.BAD_INPUT, few.kind(), few.getMessage());
	}
}
