package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.overlaplens.OverlapLensException;
import org.overlaplens.util.OptionSpec;

class SynthOptionSpecsTest {

	private static SynthPipeline.Options given() {
		final SynthPipeline.Options o = SynthOptionSpecs.SET.defaults();
		o.out = Paths.get("m");
		return o;
	}

	@Test
	void optionsAndDefaultsAreTheCommandLines() {
		final List<String> names = new ArrayList<>();
		for (final OptionSpec<SynthPipeline.Options> s : SynthOptionSpecs.SET.specs()) names.add(s.name());
		assertEquals(Arrays.asList("--out", "--tile", "--tile-height", "--layout", "--k", "--center", "--noise",
			"--offset-error", "--bit-depth", "--seed", "--supersample", "--texture", "--distortion", "--overlap",
			"--threads", "--force"), names);
		final SynthPipeline.Options d = SynthOptionSpecs.SET.defaults();
		assertEquals("2048", SynthOptionSpecs.SET.defaultText(SynthOptionSpecs.TILE));
		assertEquals("2x2", SynthOptionSpecs.SET.defaultText(SynthOptionSpecs.LAYOUT));
		assertEquals("0.02", SynthOptionSpecs.SET.defaultText(SynthOptionSpecs.NOISE));
		assertEquals("8", SynthOptionSpecs.SET.defaultText(SynthOptionSpecs.BIT_DEPTH));
		assertEquals("1", SynthOptionSpecs.SET.defaultText(SynthOptionSpecs.SEED));
		assertEquals("1", SynthOptionSpecs.SET.defaultText(SynthOptionSpecs.SUPERSAMPLE));
		assertNull(d.tileHeight);
		assertNull(d.k);
		assertNull(d.center);
		assertNull(d.overlap);
		assertTrue(SynthOptionSpecs.SET.toMap(d).isEmpty(), "synth records its options in truth.json, not through keys");
		given().validate();
	}

	/** Values as the command line gives them (typed) and as the Fiji command's text fields hold them. */
	@Test
	void textAndTypedValuesAreRead() {
		final SynthPipeline.Options o = given();
		SynthOptionSpecs.LAYOUT.set(o, "3X2");
		SynthOptionSpecs.K.set(o, "1e-7");
		SynthOptionSpecs.OVERLAP.set(o, 0.25);
		SynthOptionSpecs.BIT_DEPTH.set(o, "16");
		SynthOptionSpecs.CENTER.set(o, "60, 70");
		SynthOptionSpecs.K.set(o, ""); // an empty Fiji field: the default (here: the value before)
		assertEquals(3, o.columns);
		assertEquals(2, o.rows);
		assertEquals(1e-7, o.k);
		assertEquals(0.25, o.overlap);
		assertEquals(16, o.bitDepth);
		assertArrayEquals(new double[] { 60, 70 }, o.center);
		assertEquals("--k 'big' is not a number", assertThrows(OverlapLensException.class, () -> SynthOptionSpecs.K.set(o,
			"big")).getMessage());
	}

	@Test
	void boundsAreRefusedNamingTheOption() {
		final SynthPipeline.Options tile = given();
		tile.tile = 32;
		assertEquals("--tile must be 64..32768, not 32", assertThrows(OverlapLensException.class, tile::validate)
			.getMessage());
		final SynthPipeline.Options supersample = given();
		supersample.supersampling = 9;
		assertEquals("--supersample must be 1..8, not 9", assertThrows(OverlapLensException.class,
			supersample::validate).getMessage());
		final SynthPipeline.Options noise = given();
		noise.noise = 2;
		final OverlapLensException e = assertThrows(OverlapLensException.class, noise::validate);
		assertEquals(OverlapLensException.Kind.BAD_OPTION, e.kind());
		assertTrue(e.getMessage().startsWith("--noise "), e.getMessage());
		final SynthPipeline.Options seed = given();
		seed.seed = (1L << 53) + 1; // 2^53 + 1 reads back from truth.json as 2^53
		assertEquals("--seed must be below 2^53 in magnitude", assertThrows(OverlapLensException.class,
			seed::validate).getMessage());
		seed.seed = -SynthOptionSpecs.MAX_SEED;
		seed.validate();
		final SynthPipeline.Options bits = given();
		bits.bitDepth = 12;
		assertEquals("--bit-depth must be 8 or 16", assertThrows(OverlapLensException.class, bits::validate)
			.getMessage());
	}
}
