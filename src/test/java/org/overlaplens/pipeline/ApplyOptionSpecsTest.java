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
import org.overlaplens.fit.FitOptionSpecs;
import org.overlaplens.fit.FitOptions;
import org.overlaplens.util.OptionSpec;

class ApplyOptionSpecsTest {

	private static ApplyPipeline.Options given() {
		final ApplyPipeline.Options o = ApplyOptionSpecs.SET.defaults();
		o.project = Paths.get("p.xml");
		o.model = Paths.get("result.json");
		o.out = Paths.get("c.xml");
		return o;
	}

	@Test
	void optionsAndDefaultsAreTheCommandLines() {
		final List<String> names = new ArrayList<>();
		for (final OptionSpec<ApplyPipeline.Options> s : ApplyOptionSpecs.SET.specs()) names.add(s.name());
		assertEquals(Arrays.asList("project", "--model", "--out", "--force", "--replace", "--append", "--keep-positions",
			"--force-size", "--per-layer", "--allow-differing-layers", "--degree"), names);
		final ApplyPipeline.Options d = ApplyOptionSpecs.SET.defaults();
		assertEquals(new FitOptions().degree, d.degree);
		assertFalse(d.force || d.replace || d.append || d.keepPositions || d.forceSize || d.perLayer ||
			d.allowDifferingLayers);
		assertEquals("5", ApplyOptionSpecs.SET.defaultText(ApplyOptionSpecs.DEGREE));
		// apply records no options in a result.json
		assertTrue(ApplyOptionSpecs.SET.toMap(d).isEmpty());
		given().validate();
	}

	/** --degree has the fit's one range, 1..12, refused in one line naming it. */
	@Test
	void degreeHasTheFitsRange() {
		for (final int bad : new int[] { FitOptionSpecs.MIN_DEGREE - 1, FitOptionSpecs.MAX_DEGREE + 1 }) {
			final ApplyPipeline.Options o = given();
			o.degree = bad;
			final OverlapLensException e = assertThrows(OverlapLensException.class, o::validate);
			assertEquals(OverlapLensException.Kind.BAD_OPTION, e.kind());
			assertEquals("--degree must be 1..12, not " + bad, e.getMessage());
		}
		final ApplyPipeline.Options o = given();
		o.degree = FitOptionSpecs.MAX_DEGREE;
		o.validate();
	}

	@Test
	void replaceAndAppendExcludeEachOtherAndTheFilesAreRequired() {
		final ApplyPipeline.Options o = given();
		o.replace = o.append = true;
		assertTrue(assertThrows(OverlapLensException.class, o::validate).getMessage().startsWith("--replace and --append"));
		final ApplyPipeline.Options n = given();
		n.model = null;
		assertEquals("--model is required", assertThrows(OverlapLensException.class, n::validate).getMessage());
	}
}
