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
