package org.overlaplens.util;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;

class JsonTest {

	@Test
	void roundTripKeepsOrderAndExactDoubles() throws Exception {
		final Map<String, Object> m = new LinkedHashMap<>();
		m.put("z", 2.0e-11);
		m.put("a", Arrays.asList(1.0, -0.1, 12288.0));
		m.put("s", "quote \" and \\ and \n");
		m.put("n", null);
		m.put("i", 7);
		final String text = Json.write(m);
		@SuppressWarnings("unchecked")
		final Map<String, Object> back = (Map<String, Object>) Json.parse(text);
		assertEquals(Arrays.asList("z", "a", "s", "n", "i"), Arrays.asList(back.keySet().toArray()));
		assertEquals(2.0e-11, back.get("z"));
		assertEquals(Arrays.asList(1.0, -0.1, 12288.0), back.get("a"));
		assertEquals("quote \" and \\ and \n", back.get("s"));
		assertEquals(7.0, back.get("i"));
		assertEquals(text, Json.write(back).replace("7.0", "7"));
	}

	@Test
	void nonFiniteBecomesNull() throws Exception {
		assertEquals("[null, 1.0]\n", Json.write(new double[] { Double.NaN, 1 }));
	}

	@Test
	void malformedTextIsRefusedWithALine() {
		for (final String bad : List.of("{", "{\"a\" 1}", "[1,]", "\"abc", "{} x", "nul", "[1e]", "\n\n{\"a\":}")) {
			final Json.ParseException e = assertThrows(Json.ParseException.class, () -> Json.parse(bad), bad);
			assertEquals(true, e.getMessage().startsWith("line "), e.getMessage());
		}
	}

	@Test
	void aByteOrderMarkIsSkipped() throws Exception {
		assertEquals(Arrays.asList(1.0), Json.parse("\uFEFF[1]"));
	}
}
