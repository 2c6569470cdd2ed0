package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.overlaplens.OverlapLensException;
import org.overlaplens.util.OptionSpec;

class DemoOptionSpecsTest {

	@Test
	void optionsAndDefaultsAreTheCommandLines() {
		final List<String> names = new ArrayList<>();
		for (final OptionSpec<DemoPipeline.Options> s : DemoOptionSpecs.SET.specs()) names.add(s.name());
		assertEquals(Arrays.asList("--out", "--threads"), names);
		final DemoPipeline.Options d = DemoOptionSpecs.SET.defaults();
		assertEquals(Paths.get("overlap-lens-demo"), d.out);
		assertEquals("overlap-lens-demo", DemoOptionSpecs.SET.defaultText(DemoOptionSpecs.OUT));
		assertEquals(Runtime.getRuntime().availableProcessors(), d.threads);
		assertTrue(DemoOptionSpecs.SET.toMap(d).isEmpty());
		d.validate();
	}

	@Test
	void aBoundIsRefusedNamingTheOption() {
		final DemoPipeline.Options o = DemoOptionSpecs.SET.defaults();
		o.threads = 5000;
		final OverlapLensException e = assertThrows(OverlapLensException.class, o::validate);
		assertEquals(OverlapLensException.Kind.BAD_OPTION, e.kind());
		assertEquals("--threads must be 1..1024, not 5000", e.getMessage());
	}
}
