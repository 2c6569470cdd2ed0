package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.overlaplens.OverlapLensException;
import org.overlaplens.resample.StripResampler;
import org.overlaplens.util.OptionSpec;

class UndistortOptionSpecsTest {

	private static UndistortPipeline.Options given() {
		final UndistortPipeline.Options o = UndistortOptionSpecs.SET.defaults();
		o.input = Paths.get("p.xml");
		o.model = Paths.get("result.json");
		o.out = Paths.get("out");
		return o;
	}

	@Test
	void optionsAndDefaultsAreTheCommandLines() {
		final List<String> names = new ArrayList<>();
		for (final OptionSpec<UndistortPipeline.Options> s : UndistortOptionSpecs.SET.specs()) names.add(s.name());
		assertEquals(Arrays.asList("input", "--model", "--out", "--interpolation", "--threads", "--force",
			"--allow-differing-layers"), names);
		final UndistortPipeline.Options d = UndistortOptionSpecs.SET.defaults();
		assertEquals(StripResampler.Interpolation.BICUBIC, d.interpolation);
		assertEquals("bicubic", UndistortOptionSpecs.SET.defaultText(UndistortOptionSpecs.INTERPOLATION));
		assertEquals(Runtime.getRuntime().availableProcessors(), d.threads);
		assertEquals("0 (all cores)", UndistortOptionSpecs.SET.defaultText(UndistortOptionSpecs.THREADS));
		assertFalse(d.force || d.allowDifferingLayers);
		assertTrue(UndistortOptionSpecs.SET.toMap(d).isEmpty(), "undistort records no options");
		given().validate();
	}

	@Test
	void wordsAndThreadsAreReadAsTheCommandLineSpellsThem() {
		final UndistortPipeline.Options o = given();
		UndistortOptionSpecs.INTERPOLATION.set(o, "BiLinear");
		assertEquals(StripResampler.Interpolation.BILINEAR, o.interpolation);
		UndistortOptionSpecs.THREADS.set(o, 0);
		assertEquals(Runtime.getRuntime().availableProcessors(), o.threads);
		final OverlapLensException w = assertThrows(OverlapLensException.class, () -> UndistortOptionSpecs.INTERPOLATION
			.set(o, "nearest"));
		assertEquals("--interpolation must be bilinear or bicubic, is 'nearest'", w.getMessage());
		assertTrue(assertThrows(OverlapLensException.class, () -> UndistortOptionSpecs.THREADS.set(o, -1)).getMessage()
			.startsWith("--threads "));
	}

	@Test
	void aBoundIsRefusedNamingTheOption() {
		final UndistortPipeline.Options o = given();
		o.threads = EstimateOptions.MAX_THREADS + 1;
		final OverlapLensException e = assertThrows(OverlapLensException.class, o::validate);
		assertEquals(OverlapLensException.Kind.BAD_OPTION, e.kind());
		assertEquals("--threads must be 1..1024, not 1025", e.getMessage());
		final UndistortPipeline.Options n = given();
		n.out = null;
		assertEquals("--out is required", assertThrows(OverlapLensException.class, n::validate).getMessage());
	}
}
