package org.overlaplens.io;

import org.overlaplens.match.PointMatch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;

class MatchesCsvTest {

	@Test
	void roundTripIsExact(@TempDir final Path dir) {
		final List<PointMatch> in = Arrays.asList(new PointMatch("12", 0.1, 1e-7, "13", 12287.999999, -3.25),
			new PointMatch("a b", 1, 2, "c", 3, 4));
		final Path f = dir.resolve("matches.csv");
		MatchesCsv.write(f, in);
		final List<PointMatch> out = MatchesCsv.read(f);
		assertEquals(in.size(), out.size());
		for (int i = 0; i < in.size(); i++) assertEquals(in.get(i).toString(), out.get(i).toString());
	}

	@Test
	void garbageIsRefusedWithFileAndLine() {
		final String h = MatchesCsv.HEADER + "\n";
		assertMessage("m.csv:3: 'NaN' is not a number".replace("'NaN' is not a number", "coordinate 'NaN' is not finite"),
			h + "1,2,3,4,5,6\n1,NaN,3,4,5,6\n");
		assertMessage("m.csv:2: 'x' is not a number", h + "1,x,3,4,5,6\n");
		assertMessage("m.csv:2: expected 6 comma-separated fields, found 5", h + "1,2,3,4,5\n");
		assertMessage("m.csv:2: empty tile id", h + ",2,3,4,5,6\n");
		assertTrue(message("").startsWith("m.csv: empty file"));
		assertTrue(message("x,y\n").startsWith("m.csv:1: expected the header"));
	}

	private static void assertMessage(final String expected, final String text) {
		assertEquals(expected, message(text));
	}

	private static String message(final String text) {
		return assertThrows(OverlapLensException.class, () -> MatchesCsv.parse(text, "m.csv")).getMessage();
	}
}
