package org.overlaplens.model;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;

import java.util.Arrays;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.overlaplens.util.Json;

class LensFamilyTest {

	/** The spellings of --model and result.json's model.type: renaming one would break every result.json. */
	@Test
	void familiesAreSpelledAsInResultJson() {
		assertEquals(Arrays.asList("division", "division2", "brown", "polynomial"), org.overlaplens.util.Choices.labels(
			LensFamily.values()));
		for (final LensFamily f : LensFamily.values()) assertSame(f, LensFamily.find(f.toString()));
		assertNull(LensFamily.find("fisheye"));
		assertSame(LensFamily.DIVISION, LensFamily.find("DIVISION"), "words in any case (util.Choices)");
	}

	@Test
	void identityHasTheFamilysParametersAndMovesNothing() {
		final int[] counts = { 3, 4, 4, 2 * PolynomialModel.termCount(5) };
		final double[] p = new double[2];
		for (final LensFamily f : LensFamily.values()) {
			final LensModel m = f.identity(640, 480, 5);
			assertSame(f, LensFamily.of(m), f + " type");
			assertEquals(counts[f.ordinal()], m.parameterCount(), f + " parameters");
			assertEquals(counts[f.ordinal()], f.parameterCount(5), f + " parameterCount");
			assertEquals(640, m.width);
			assertEquals(480, m.height);
			m.apply(123.5, 456.25, p);
			assertEquals(123.5, p[0], 1e-9, f + " x");
			assertEquals(456.25, p[1], 1e-9, f + " y");
		}
		assertEquals(2 * PolynomialModel.termCount(3), LensFamily.POLYNOMIAL.parameterCount(3));
	}

	/** Every family reads back what it writes, through the JSON text. */
	@Test
	@SuppressWarnings("unchecked")
	void everyFamilyReadsWhatItsModelWrites() throws Exception {
		for (final LensModel m : LensModelTest.families()) {
			final Map<String, Object> json = (Map<String, Object>) Json.parse(Json.write(m.toJson()));
			final LensModel back = ModelJson.lensModel(json, "test.json");
			assertSame(LensFamily.of(m), LensFamily.of(back));
			assertArrayEquals(m.parameters(), back.parameters(), 1e-9, m.type());
		}
	}
}
