package org.overlaplens.testmontage;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;

import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * The real estimate command (cli Main) on montages of both renderers, 2x2 of 1024 px with the report's
 * relative distortion and offsets 4 px off: K within 4 of its stated standard errors, each centre
 * coordinate within 4 of its own, and the standard error itself small (so a wide error bar cannot make the
 * test pass). scripts/bench-accuracy.sh runs the same over many seeds and cases.
 */
class EndToEndAccuracyTest {

	static final int TILE = 1024;

	@TempDir
	Path dir;

	@ParameterizedTest
	@ValueSource(longs = { 1, 2, 3 })
	void testMontageWithRealEmTexture(final long seed) throws Exception {
		Assumptions.assumeTrue(EmTextures.realAvailable(), EmTextures.ISBI +
			" is absent (a user's clone): skipping estimate on the real-EM test montage");
		check(AccuracyCase.Renderer.TESTMONTAGE, seed, EmTextures.real());
	}

	@ParameterizedTest
	@ValueSource(longs = { 1 })
	void testMontageWithProceduralTexture(final long seed) throws Exception {
		check(AccuracyCase.Renderer.TESTMONTAGE, seed, EmTextures.procedural(512, 5, 17));
	}

	@ParameterizedTest
	@ValueSource(longs = { 1, 2, 3 })
	void synthMontage(final long seed) throws Exception {
		check(AccuracyCase.Renderer.SYNTH, seed, null);
	}

	/**
	 * Montages of the benchmark on which estimate stopped with an internal error (issue 13): SIFT's
	 * ArrayIndexOutOfBoundsException (index 364, length 360) in DescriptorBuilder.accumulateUpright. Fixed in
	 * DescriptorBuilder.binFloor; these montages keep it fixed.
	 */
	@ParameterizedTest
	@CsvSource({ "DEFAULT, 1024, 17", "K_NEGATIVE, 768, 8" })
	void montagesThatCrashedSift(final AccuracyCase c, final int tile, final long seed) throws Exception {
		Assumptions.assumeTrue(EmTextures.realAvailable(), EmTextures.ISBI + " is absent: skipping");
		check(c, AccuracyCase.Renderer.TESTMONTAGE, tile, seed, EmTextures.real());
	}

	/**
	 * Issue 25 on a montage of the independent renderer (strong K, rigid tiles): corrected.xml, parsed back and
	 * each inlier match mapped through its patch's NonLinearTransform and then its affine, fits as closely as the
	 * fit's after-residual (CorrectedPlacementsTest does the same on synth's montages).
	 */
	@ParameterizedTest
	@ValueSource(longs = { 4 })
	void correctedProjectFitsAsWrittenOnTheIndependentRenderer(final long seed) throws Exception {
		final AccuracyCase.Montage m = AccuracyCase.K_STRONG.render(AccuracyCase.Renderer.TESTMONTAGE, 768, seed,
			EmTextures.best(), dir.resolve("montage"));
		final Path out = dir.resolve("estimate");
		final Accuracy.Run run = Accuracy.estimate(m.project, out, 2, "--tile-model", "rigid");
		assertEquals(0, run.rc, run.err);
		final java.util.List<String[]> inliers = org.overlaplens.pipeline.CorrectedPlacementsTest.inliers(out.resolve(
			"matches.csv"));
		final double written = org.overlaplens.pipeline.CorrectedPlacementsTest.disagreement(org.overlaplens.trakem2
			.TrakEM2ProjectReader.read(out.resolve("corrected.xml")), inliers, true);
		final double raw = org.overlaplens.pipeline.CorrectedPlacementsTest.disagreement(org.overlaplens.trakem2
			.TrakEM2ProjectReader.read(m.project), inliers, false);
		final java.util.Map<?, ?> result = (java.util.Map<?, ?>) org.overlaplens.util.Json.parse(new String(java.nio.file
			.Files.readAllBytes(out.resolve("result.json")), java.nio.charset.StandardCharsets.UTF_8));
		final double after = ((Number) ((java.util.Map<?, ?>) ((java.util.Map<?, ?>) result.get("residual_px")).get(
			"after")).get("rms")).doubleValue();
		System.out.printf("independent renderer, strong K, rigid: corrected.xml as written %.4f px, after %.4f px, raw " +
			"project %.4f px%n", written, after, raw);
		assertTrue(written <= 1.1 * after, "as written " + written + " px, after-residual " + after + " px");
		assertTrue(written < 0.5 * raw, "as written " + written + " px, raw project " + raw + " px");
	}

	private void check(final AccuracyCase.Renderer renderer, final long seed, final EmTextures textures) throws Exception {
		check(AccuracyCase.DEFAULT, renderer, TILE, seed, textures);
	}

	private void check(final AccuracyCase c, final AccuracyCase.Renderer renderer, final int tile, final long seed,
		final EmTextures textures) throws Exception
	{
		final AccuracyCase.Montage m = c.render(renderer, tile, seed, textures, dir.resolve("montage"));
		final Path out = dir.resolve("estimate");
		final Accuracy.Run run = Accuracy.estimate(m.project, out, 2);
		assertEquals(0, run.rc, run.err);
		final Accuracy a = Accuracy.read(out.resolve("result.json"), m.k, m.centerX, m.centerY);
		final String what = renderer + " seed " + seed + ": " + a;
		assertTrue(a.seK < 0.1 * Math.abs(m.k), "standard error of K below 10%: " + what);
		assertTrue(a.seX < 0.05 * tile && a.seY < 0.05 * tile, "standard errors of the centre below 5% of the tile: " + what);
		assertTrue(Math.abs(a.zK()) <= 4, "K within 4 standard errors: " + what);
		assertTrue(Math.abs(a.zX()) <= 4 && Math.abs(a.zY()) <= 4, "centre within 4 standard errors: " + what);
	}
}
