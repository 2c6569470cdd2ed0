package org.overlaplens.util;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.Arrays;
import java.util.Locale;

import org.junit.jupiter.api.Test;
import org.overlaplens.OverlapLensException;

class ChoicesTest {

	enum Colour {
		RED, DARK_GREEN;

		@Override
		public String toString() {
			return name().toLowerCase(Locale.ROOT).replace('_', '-');
		}
	}

	@Test
	void wordsAreTheConstantsToString() {
		assertEquals(Arrays.asList("red", "dark-green"), Choices.labels(Colour.values()));
		assertSame(Colour.DARK_GREEN, Choices.find(Colour.values(), "dark-green"));
		assertNull(Choices.find(Colour.values(), "DARK_GREEN"), "the word, not the constant's name");
		assertNull(Choices.find(Colour.values(), null));
		assertSame(Colour.DARK_GREEN, Choices.find(Colour.values(), "Dark-Green"), "a word in any case");
		assertSame(Colour.RED, Choices.parse("--colour", "RED", Colour.values()));
		assertSame(Colour.RED, Choices.parse("--colour", "red", Colour.values()));
		assertEquals("--colour 'blue': expected one of red, dark-green", assertThrows(OverlapLensException.class,
			() -> Choices.parse("--colour", "blue", Colour.values())).getMessage());
	}
}
