package org.overlaplens.report;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Arrays;
import java.util.Collections;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.overlaplens.analysis.PairDifferences;
import org.overlaplens.analysis.PatchStatistics;
import org.overlaplens.fit.FitOptions;
import org.overlaplens.fit.LensEstimator;
import org.overlaplens.fit.LensFit;
import org.overlaplens.fit.SyntheticMatches;
import org.overlaplens.model.RadialDivisionModel;

/** The figures' distortion centre and Figure 1's panel titles. */
class EstimateFiguresTest {

	@Test
	void theCentreIsTheModelsWhereItHasOne() {
		final SyntheticMatches s = SyntheticMatches.report(1024);
		final LensFit fit = LensEstimator.estimate(s.matches(RadialDivisionModel.division(1024, 1024, 1e-8, 520, 500),
			600, 0.3, 0.02, 3), s.sizes, s.perturbedOffsets(2, 4), "T0", FitOptions.reportMethod());
		final double[] c = EstimateFigures.centre(fit);
		final java.util.List<String> names = Arrays.asList(fit.model.reportNames());
		assertArrayEquals(new double[] { fit.modelValues[names.indexOf("xc")], fit.modelValues[names.indexOf("yc")] }, c,
			0);
	}

	@Test
	void panelTitlesNameBothTiles() {
		final java.util.List<PatchStatistics.Patch> patches = PatchStatistics.compute(Collections.singletonList(
			new PairDifferences("T0T1", new double[] { 10, 50 }, new double[] { 10, 20 }, new double[] { 0.1, 0.7 },
				new double[] { 0.2, 0.3 })), 300, 300, 4);
		final Map<String, String> t = EstimateFigures.pairTitles(new EstimateRun.Analyses(null, patches, null, ""), Arrays
			.asList("a (oid 5)", "b (oid 6)"));
		assertEquals(Collections.singletonMap("T0T1", "a (oid 5) and b (oid 6)"), t);
	}
}
