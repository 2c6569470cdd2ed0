package org.overlaplens.report;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

/** A model's parameters in words, with their units. */
class ModelTextTest {

	@Test
	void unitsGoWithTheParameters() {
		assertEquals(" px^-2", ModelText.unit("K"));
		assertEquals(" px^-4", ModelText.unit("K2"));
		assertEquals(" px", ModelText.unit("xc"));
		assertEquals("", ModelText.unit("a3"));
	}
}
