package org.overlaplens.trakem2real;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.model.ModelJson;
import org.overlaplens.model.PointMap;
import org.overlaplens.util.Json;

/**
 * TrakEM2's own montage (driver montage.groovy) of the raw synthetic montage and of the corrected project of
 * {@code estimate}, judged against the montage's truth (truth.json: world = offset + x_u(x_d)) over a 5 x 5 grid of
 * every tile, modulo one affine for the whole montage: the corrected project must montage far closer to the truth.
 */
class MontageInTrakEM2Test {

	@TempDir
	static Path dir;

	static double rawError, correctedError, rawMax, correctedMax;
	static double[] asWritten;

	@BeforeAll
	@SuppressWarnings("unchecked")
	static void montageBoth() throws Exception {
		RealTrakEM2.assumeAvailable();
		final Path montage = SharedMontage.project().getParent(), lens = SharedMontage.lens();
		final Map<String, Object> answer = RealTrakEM2.run("montage.groovy", dir, false, montage.resolve("project.xml")
			.toString(), lens.resolve("corrected.xml").toString()).answer;
		final Map<String, Object> truth = (Map<String, Object>) Json.read(montage.resolve("truth.json"));
		final double[] raw = error((List<Map<String, Object>>) answer.get("project.xml"), truth);
		final double[] corrected = error((List<Map<String, Object>>) answer.get("corrected.xml"), truth);
		asWritten = error((List<Map<String, Object>>) answer.get("corrected.xml as written"), truth);
		rawError = raw[0];
		rawMax = raw[1];
		correctedError = corrected[0];
		correctedMax = corrected[1];
	}

	/** Mean and largest distance of TrakEM2's world points from the truth's, after the best affine of the whole. */
	@SuppressWarnings("unchecked")
	static double[] error(final List<Map<String, Object>> patches, final Map<String, Object> truth) {
		final PointMap lens = ModelJson.fromJson((Map<String, Object>) truth.get("model"), "truth.json");
		final Map<String, List<Number>> offsets = (Map<String, List<Number>>) truth.get("offsets");
		final List<double[]> trakem2 = new ArrayList<>(), expected = new ArrayList<>();
		assertEquals(4, patches.size());
		for (final Map<String, Object> p : patches) {
			final List<Number> o = offsets.get((String) p.get("oid"));
			for (final List<Number> s : (List<List<Number>>) p.get("samples")) {
				final double[] u = new double[2];
				lens.apply(s.get(0).doubleValue(), s.get(1).doubleValue(), u);
				expected.add(new double[] { o.get(0).doubleValue() + u[0], o.get(1).doubleValue() + u[1] });
				trakem2.add(new double[] { s.get(2).doubleValue(), s.get(3).doubleValue() });
			}
		}
		return AffineFit.distances(trakem2, expected);
	}

	@Test
	void theCorrectedProjectMontagesCloserToTheTruth() {
		final String figures = String.format(java.util.Locale.ROOT,
			"TrakEM2's montage against the truth: raw %.3f px mean (%.3f max), corrected %.3f px mean (%.3f max)", rawError,
			rawMax, correctedError, correctedMax);
		final String all = figures + String.format(java.util.Locale.ROOT, "; corrected.xml as written, no montage: %.3f px " +
			"mean (%.3f max)", asWritten[0], asWritten[1]);
		System.out.println(all);
		assertTrue(correctedError < 0.5 * rawError, all);
		assertTrue(correctedMax < 0.5 * rawMax, all);
		assertTrue(correctedError < 0.25, all);
	}

	/**
	 * What a user gets without re-running the montage (issue 25 item 4): corrected.xml carries the fitted
	 * placements, so as written it is as close to the truth as after TrakEM2's montage.
	 */
	@Test
	void theCorrectedProjectFitsAsWrittenWithoutAMontage() {
		final String figures = String.format(java.util.Locale.ROOT, "corrected.xml as written: %.3f px mean (%.3f max); " +
			"after TrakEM2's montage %.3f px mean; raw after the montage %.3f px", asWritten[0], asWritten[1],
			correctedError, rawError);
		assertTrue(asWritten[0] < 0.1 * rawError, figures);
		assertTrue(asWritten[0] < 0.25 && asWritten[1] < 0.5, figures);
	}
}
