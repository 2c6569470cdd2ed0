package org.overlaplens.io;

import org.overlaplens.match.PointMatch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.overlaplens.fit.FitOptions;
import org.overlaplens.fit.LensEstimator;
import org.overlaplens.fit.LensFit;
import org.overlaplens.fit.SyntheticMatches;
import org.overlaplens.model.RadialDivisionModel;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;
import org.overlaplens.util.AtomicFiles;

class MatchesCsvTest {

	@Test
	void roundTripIsExact(@TempDir final Path dir) {
		final List<PointMatch> in = Arrays.asList(new PointMatch("12", 0.1, 1e-7, "13", 12287.999999, -3.25),
			new PointMatch("a b", 1, 2, "c", 3, 4));
		final Path f = dir.resolve("matches.csv");
		AtomicFiles.write(f, MatchesCsv.encode(in));
		final List<PointMatch> out = MatchesCsv.read(f);
		assertEquals(in.size(), out.size());
		for (int i = 0; i < in.size(); i++) assertEquals(in.get(i).toString(), out.get(i).toString());
	}

	/** issue 16: estimate's matches.csv has residual_px and inlier at the end; fit reads it as the old one. */
	@Test
	void fitColumnsAreAppendedAndReadersIgnoreThem(@TempDir final Path dir) throws Exception {
		final SyntheticMatches s = SyntheticMatches.report(1024);
		final List<PointMatch> in = new java.util.ArrayList<>(s.matches(RadialDivisionModel.division(1024, 1024, 1.2e-8,
			530, 500), 400, 0.3, 0, 5));
		final PointMatch g = in.get(0);
		in.add(new PointMatch(g.tileA, g.xa, g.ya, g.tileB, g.xb + 40, g.yb)); // an outlier
		final LensFit fit = LensEstimator.estimate(in, s.sizes, s.offsets, "T0", FitOptions.reportMethod());
		final Path f = dir.resolve("matches.csv");
		AtomicFiles.write(f, MatchesCsv.encode(in, fit.matchResiduals()));
		final List<String> lines = Files.readAllLines(f);
		assertEquals("tile_a,x_a,y_a,tile_b,x_b,y_b,residual_px,inlier", lines.get(0));
		final String[] last = lines.get(lines.size() - 1).split(",");
		assertEquals("false", last[7]);
		assertTrue(Double.parseDouble(last[6]) > 30, lines.get(lines.size() - 1));
		int inliers = 0;
		for (final String l : lines.subList(1, lines.size())) if (l.endsWith(",true")) inliers++;
		assertEquals(fit.inliers, inliers);
		final List<PointMatch> back = MatchesCsv.read(f);
		assertEquals(in.size(), back.size());
		for (int i = 0; i < in.size(); i++) assertEquals(in.get(i).toString(), back.get(i).toString());
		// an old file (six columns) and another tool's extra columns read as well
		assertEquals(1, MatchesCsv.parse(MatchesCsv.HEADER + "\n1,2,3,4,5,6\n", "m.csv").size());
		assertEquals(5, MatchesCsv.parse(MatchesCsv.HEADER + ",score\n1,2,3,4,5,6,0.9\n", "m.csv").get(0).xb);
	}

	@Test
	void extraColumnsNeedNamesAndFullRows() {
		assertEquals("m.csv:2: expected 8 comma-separated fields, found 6", message(MatchesCsv.HEADER + "," +
			MatchesCsv.FIT_COLUMNS + "\n1,2,3,4,5,6\n"));
		assertTrue(message(MatchesCsv.HEADER + ",,x\n1,2,3,4,5,6,7,8\n").contains("column 7 of the header has no name"));
		assertTrue(message("x_a,tile_a,y_a,tile_b,x_b,y_b\n").startsWith("m.csv:1: expected the header"));
	}

	@Test
	void garbageIsRefusedWithFileAndLine() {
		final String h = MatchesCsv.HEADER + "\n";
		assertMessage("m.csv:3: 'NaN' is not a number".replace("'NaN' is not a number", "coordinate 'NaN' is not finite"),
			h + "1,2,3,4,5,6\n1,NaN,3,4,5,6\n");
		assertMessage("m.csv:2: 'x' is not a number", h + "1,x,3,4,5,6\n");
		assertMessage("m.csv:2: expected 6 comma-separated fields, found 5", h + "1,2,3,4,5\n");
		assertMessage("m.csv:2: empty tile id", h + ",2,3,4,5,6\n");
		assertMessage("m.csv:3: tile 'A' matched with itself (tile_a = tile_b); a match joins two tiles", h +
			"A,2,3,B,5,6\nA,2,3,A,5,6\n");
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
