package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.zip.GZIPInputStream;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.fit.FitOptions;
import org.overlaplens.fit.LensFit;
import org.overlaplens.fit.ModelChoice;
import org.overlaplens.fit.SyntheticMatches;
import org.overlaplens.io.LensCalibrationFile;
import org.overlaplens.io.MatchesCsv;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.FieldError;
import org.overlaplens.model.PointMap;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.util.AtomicFiles;
import org.overlaplens.util.Json;

class FitPipelineTest {

	@Test
	void initialOffsetsAreMedianDisplacementsChainedFromTheFixedTile() {
		final List<PointMatch> m = new ArrayList<>();
		// A -> B: offset_B = offset_A + (a - b) = (900, 2); B -> C: (0, 800); one gross outlier per pair
		for (int i = 0; i < 9; i++) {
			m.add(new PointMatch("A", 950 + i, 100 + 10 * i, "B", 50 + i, 98 + 10 * i));
			m.add(new PointMatch("C", 10 + 5 * i, 20, "B", 10 + 5 * i, 820));
		}
		m.add(new PointMatch("A", 950, 100, "B", 10, 10));
		m.add(new PointMatch("C", 10, 20, "B", 100, 100));
		final Map<String, double[]> off = FitPipeline.initialOffsets(m, "A");
		assertEquals(0, off.get("A")[0], 0);
		assertEquals(900, off.get("B")[0], 1e-12);
		assertEquals(2, off.get("B")[1], 1e-12);
		assertEquals(900, off.get("C")[0], 1e-12);
		assertEquals(802, off.get("C")[1], 1e-12);
	}

	/** Issue 15 item 6: fit MATCHES.csv --model auto makes estimate's choice and writes its model_choice. */
	@Test
	void autoOnMatchesCsvChoosesBySpatialCrossValidation(@TempDir final Path dir) throws Exception {
		final int w = 768;
		final SyntheticMatches s = SyntheticMatches.grid(w, 3, 3, 0.25);
		final List<PointMatch> m = s.matches(RadialDivisionModel.division(w, w, 1.5e-8, 400, 370), 300, 0.3, 0.02, 7);
		final Path csv = dir.resolve("matches.csv");
		AtomicFiles.write(csv, MatchesCsv.encode(m));
		final FitOptions o = FitOptions.reportMethod();
		o.model = ModelChoice.AUTO;
		o.degree = 3;
		o.folds = 2;
		final LensFit fit = FitPipeline.run(options(csv, w, w, dir.resolve("out"), o), Progress.lines(new java.io.PrintWriter(new java.io.StringWriter())));
		assertEquals("division", fit.model.type(), fit.modelChoice.model.reason);
		final Map<?, ?> root = (Map<?, ?>) Json.parse(new String(Files.readAllBytes(dir.resolve("out").resolve(
			"result.json")), StandardCharsets.UTF_8));
		final Map<?, ?> mc = (Map<?, ?>) root.get("model_choice");
		assertNotNull(mc, "result.json records the choice");
		// division, division2, brown, polynomial of degree 2 and 3 (--degree 3 caps the degrees tried)
		assertEquals(5, ((List<?>) mc.get("candidates")).size());
		assertEquals("division", ((Map<?, ?>) mc.get("chosen")).get("model"));
		assertEquals(fit.modelChoice.model.reason, mc.get("reason"));
	}

	static final Path CALIBRATIONS = Paths.get("..", "shared", "data", "render-lens-calibrations", "calibrations.json");

	/**
	 * Issue 15's 3x3 @ 20% target on real data: the matches (the fixture, 7578 of them, first six columns at 1e-4
	 * px) of synth's 3x3 montage with 20% overlap, 1280 x 1080 px tiles, rendered through the real TEMCA
	 * calibration 141028offset_temca2_camera2 (../shared; synth --distortion, --offset-error 4, --seed 1, matched
	 * by estimate). By spatial CV alone auto chose the quartic, 0.226 px rms off over the tile (the cubic: 0.062
	 * px): the strips' edges favour it, and it swings in the interior no match sees. The tile score (the CV plus
	 * the correction's variance over the tile) must keep the choice within 0.1 px of the true field.
	 */
	@Test
	void autoOnARealFieldSeenThroughTwentyPercentStripsHoldsOverTheWholeTile(@TempDir final Path dir) throws Exception {
		Assumptions.assumeTrue(Files.isRegularFile(CALIBRATIONS), CALIBRATIONS + " is absent (the real lens " +
			"calibrations of ../shared); skipped");
		PointMap field = null;
		for (final LensCalibrationFile.Calibration c : LensCalibrationFile.read(CALIBRATIONS))
			if (c.id.equals("141028offset_temca2_camera2")) field = SynthPipeline.field(c.transform, 1280, 1080);
		assertNotNull(field, "calibration 141028offset_temca2_camera2 in " + CALIBRATIONS);
		final Path csv = dir.resolve("matches.csv");
		try (java.io.InputStream in = new GZIPInputStream(FitPipelineTest.class.getResourceAsStream(
			"camera2-3x3-20-matches.csv.gz")))
		{
			Files.copy(in, csv);
		}
		final FitOptions o = FitOptions.reportMethod();
		o.model = ModelChoice.AUTO;
		o.folds = 2;
		final LensFit fit = FitPipeline.run(options(csv, 1280, 1080, dir.resolve("out"), o), Progress.lines(new java.io.PrintWriter(new java.io.StringWriter())));
		final double none = FieldError.of((x, y, out) -> {
			out[0] = x;
			out[1] = y;
		}, field, 1280, 1080).rms, err = FieldError.of(fit.model, field, 1280, 1080).rms;
		assertTrue(none > 2, "the field bends the tile by " + none + " px rms");
		assertTrue(err < 0.1, fit.modelChoice.model.chosen().label() + ": " + err + " px rms off over the tile; " + fit
			.modelChoice.model.reason);
	}

	static FitPipeline.Options options(final Path csv, final int w, final int h, final Path out, final FitOptions fit) {
		final FitPipeline.Options o = new FitPipeline.Options();
		o.matches = csv;
		o.width = w;
		o.height = h;
		o.out = out;
		o.fit = fit;
		return o;
	}
}
