package org.overlaplens.util;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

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

	/** gson's reader underneath: its location goes to the front, its advice and troubleshooting link go. */
	@Test
	void refusalsAreOneLineWithLineAndColumn() throws Exception {
		final String[][] cases = { { "\n\n{\"a\":}", "line 3, column 6: expected value" },
			{ "[1,]", "line 1, column 5: malformed JSON" }, { "{\"a\":1,}", "line 1, column 9: expected a quoted key" },
			{ "[[1]", "line 1, column 5: unexpected end of JSON" }, { "{} x", "line 1, column 5: unexpected text after " +
				"the JSON value" }, { "[\"\\x\"]", "line 1, column 5: invalid escape sequence" } };
		for (final String[] c : cases)
			assertEquals(c[1], assertThrows(Json.ParseException.class, () -> Json.parse(c[0])).getMessage(), c[0]);
		final String deep = "[".repeat(300) + "]".repeat(300);
		assertTrue(assertThrows(Json.ParseException.class, () -> Json.parse(deep)).getMessage().endsWith(
			": nested too deeply"));
		assertEquals(1, ((List<?>) Json.parse("[".repeat(255) + "1" + "]".repeat(255))).size());
	}

	/** Numbers keep Double.valueOf's reading: exact nearest doubles, -0 stays negative, overflow is infinite. */
	@Test
	void numbersAreDoubles() throws Exception {
		assertEquals(Arrays.asList(0.0015, -2.0, 325.0, -0.0, Double.POSITIVE_INFINITY), Json.parse(
			"[1.5e-3, -2, 3.25E2, -0, 1e999]"));
	}

	@Test
	void aByteOrderMarkIsSkipped() throws Exception {
		assertEquals(Arrays.asList(1.0), Json.parse("\uFEFF[1]"));
	}

	@Test
	void aFileIsReadWithOneLineErrorsNamingIt(@org.junit.jupiter.api.io.TempDir final java.nio.file.Path dir)
		throws Exception
	{
		final java.nio.file.Path good = dir.resolve("good.json"), bad = dir.resolve("bad.json");
		java.nio.file.Files.write(good, "{\"a\": [1, 2]}".getBytes("UTF-8"));
		java.nio.file.Files.write(bad, "{\"a\": ".getBytes("UTF-8"));
		assertEquals(Arrays.asList(1.0, 2.0), ((Map<?, ?>) Json.read(good)).get("a"));
		final String m = assertThrows(org.overlaplens.OverlapLensException.class, () -> Json.read(bad)).getMessage();
		assertTrue(m.startsWith(bad + ": is not valid JSON: line 1") && !m.contains("\n"), m);
		final String missing = assertThrows(org.overlaplens.OverlapLensException.class, () -> Json.read(dir.resolve(
			"none.json"))).getMessage();
		assertTrue(missing.contains("none.json: cannot read"), missing);
	}

	/** A double[] in a tree is written as the list that parsing gives back. */
	@Test
	void listOfDoublesRoundTrips() throws Exception {
		final java.util.List<Object> l = Json.list(new double[] { 1.5, -2, Double.NaN });
		assertEquals(java.util.Arrays.<Object> asList(1.5, -2.0, Double.NaN), l);
		assertEquals("[1.5, -2.0, null]\n", Json.write(l));
	}
}
