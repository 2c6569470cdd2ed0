package org.overlaplens.fiji;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Arrays;
import java.util.HashSet;
import java.util.Set;

import org.junit.jupiter.api.Test;

class OptionNamesTest {

	private static final Set<String> PARAMETERS = new HashSet<>(Arrays.asList("offsetTolerance", "folds", "sweepDx",
		"sweepDy", "window", "analysisWindow"));

	@Test
	void namesTheCommandsParametersInCamelCase() {
		assertEquals("offsetTolerance 5000 is too large (at most 2000)", OptionNames.asParameters(
			"--offset-tolerance 5000 is too large (at most 2000)", PARAMETERS));
		assertEquals("p.xml: tile 6: check its offset (raise offsetTolerance)", OptionNames.asParameters(
			"p.xml: tile 6: check its offset (raise --offset-tolerance)", PARAMETERS));
		assertEquals("sweepDx and sweepDy go together", OptionNames.asParameters("--sweep-dx and --sweep-dy go together",
			PARAMETERS));
		assertEquals("window/analysisWindow 900 px", OptionNames.asParameters("--window/--analysis-window 900 px",
			PARAMETERS));
	}

	@Test
	void leavesFileNamesAndOtherOptionsAlone() {
		assertEquals("/data/a--folds.xml: exists; pass --force", OptionNames.asParameters(
			"/data/a--folds.xml: exists; pass --force", PARAMETERS));
		assertEquals("---folds", OptionNames.asParameters("---folds", PARAMETERS));
	}

	@Test
	void camelCase() {
		assertEquals("contrastThreshold", OptionNames.camel("contrast-threshold"));
		assertEquals("threads", OptionNames.camel("threads"));
	}
}
