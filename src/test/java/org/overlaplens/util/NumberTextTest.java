package org.overlaplens.util;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Locale;

import org.junit.jupiter.api.Test;

class NumberTextTest {

	@Test
	void wholeNumbersArePlainIntegersBelow1e15() {
		assertEquals("300", NumberText.integerOrShortest(300));
		assertEquals("0", NumberText.integerOrShortest(-0.0));
		assertEquals("0.30000000000000004", NumberText.integerOrShortest(0.1 + 0.2));
		assertEquals("1.0E15", NumberText.integerOrShortest(1e15));
		assertEquals("NaN", NumberText.integerOrShortest(Double.NaN));
		assertEquals("59", NumberText.integerOrSignificant(59, 4));
		assertEquals("0.1235", NumberText.integerOrSignificant(0.123456, 4));
		assertEquals("0.5000", NumberText.integerOrSignificant(0.5, 4));
		assertEquals("Infinity", NumberText.integerOrSignificant(Double.POSITIVE_INFINITY, 4));
	}

	@Test
	void trimmedDropsTrailingZerosOfPlainDecimalsOnly() {
		assertEquals("0.5", NumberText.integerOrTrimmed(0.5, 6));
		assertEquals("2.33333", NumberText.integerOrTrimmed(7.0 / 3, 6));
		assertEquals("-1.00000e-07", NumberText.integerOrTrimmed(-1e-7, 6));
		assertEquals("1.00000e+15", NumberText.integerOrTrimmed(1e15, 6));
		assertEquals("NaN", NumberText.integerOrTrimmed(Double.NaN, 6));
		assertEquals("120", NumberText.integerOrTrimmed(120, 6));
	}

	/** A comma-decimal default locale (German Fiji) must not leak into files. */
	@Test
	void formsIgnoreTheDefaultLocale() {
		final Locale before = Locale.getDefault();
		try {
			Locale.setDefault(Locale.GERMANY);
			assertEquals("0.125", NumberText.fixed(0.125, 3));
			assertEquals("1.5e-05", NumberText.scientific(1.5e-5, 1));
			assertEquals("0.1250", NumberText.significant(0.125, 4));
			assertEquals("0.125", NumberText.integerOrTrimmed(0.125, 6));
		}
		finally {
			Locale.setDefault(before);
		}
	}

	/** An option's value as the user typed it: "600", not "600.0"; else 4 significant digits. */
	@Test
	void asTypedKeepsWholeNumbersWhole() {
		assertEquals("600", NumberText.asTyped(600));
		assertEquals("-3", NumberText.asTyped(-3));
		assertEquals("0.2500", NumberText.asTyped(0.25));
		assertEquals("1.235e+09", NumberText.asTyped(1234567890.5));
	}
}
