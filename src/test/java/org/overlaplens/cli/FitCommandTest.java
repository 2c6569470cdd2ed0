package org.overlaplens.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.fit.SyntheticMatches;
import org.overlaplens.util.AtomicFiles;
import org.overlaplens.util.Json;
import org.overlaplens.io.MatchesCsv;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.RadialDivisionModel;

class FitCommandTest {

	static String[] run(final String... args) {
		final StringWriter out = new StringWriter(), err = new StringWriter();
		final int rc = Main.run(args, new PrintWriter(out), new PrintWriter(err));
		return new String[] { Integer.toString(rc), out.toString(), err.toString() };
	}

	@SuppressWarnings("unchecked")
	@Test
	void fitsMatchesCsvEndToEnd(@TempDir final Path dir) throws Exception {
		final int w = 1024;
		final SyntheticMatches s = SyntheticMatches.report(w);
		final RadialDivisionModel truth = RadialDivisionModel.division(w, w, 1.2e-8, 530, 500);
		final List<PointMatch> m = s.matches(truth, 1500, 0.3, 0.03, 5);
		final Path csv = dir.resolve("matches.csv");
		AtomicFiles.write(csv, MatchesCsv.encode(m));
		final byte[] before = Files.readAllBytes(csv);
		final Path out = dir.resolve("out");
		final String[] r = run("fit", csv.toString(), "--tile-size", w + "," + w, "--out", out.toString(),
			"--sweep-dx", "-10:10:5", "--sweep-dy", "-5:5:5");
		assertEquals("0", r[0], r[2]);
		assertTrue(r[1].contains("division model"), r[1]);
		// issue 15: the verdict last, decision first (a 2.7 px division field on the report's geometry: apply), then
		// the next step (issue 25: for apply too, naming what exists)
		final String[] printed = r[1].trim().split("\n");
		assertTrue(printed[printed.length - 2].startsWith("verdict: apply (correction "), r[1]);
		assertTrue(printed[printed.length - 1].startsWith("  next step: use the correction: open corrected.xml"), r[1]);
		final Map<String, Object> root = (Map<String, Object>) Json.parse(new String(Files.readAllBytes(out.resolve(
			"result.json")), java.nio.charset.StandardCharsets.UTF_8));
		final Map<String, Object> model = (Map<String, Object>) root.get("model");
		assertEquals(1.2e-8, (Double) model.get("K"), 0.02 * 1.2e-8);
		final Map<String, Object> off = (Map<String, Object>) root.get("offsets");
		final List<Double> t3 = (List<Double>) off.get("T3");
		assertEquals(s.offsets.get("T3")[0], t3.get(0), 0.3);
		assertEquals(s.offsets.get("T3")[1], t3.get(1), 0.3);
		final Map<String, Object> nlt = (Map<String, Object>) root.get("nonlinear_transform");
		assertEquals("lenscorrection.NonLinearTransform", nlt.get("class"), "apply-ready, as estimate's");
		assertTrue((Double) nlt.get("max_fit_error_px") < 0.01);
		final Map<String, Object> render = (Map<String, Object>) Json.parse(new String(Files.readAllBytes(out.resolve(
			"render_transform.json")), java.nio.charset.StandardCharsets.UTF_8));
		assertEquals(nlt.get("data"), render.get("dataString"), "render's spec carries the same data string");
		assertTrue(Files.size(out.resolve("sweep.png")) > 1000);
		assertEquals(16, Files.readAllLines(out.resolve("sweep.csv")).size());
		assertTrue(java.util.Arrays.equals(before, Files.readAllBytes(csv)), "input modified");
		// issue 16: the build that wrote it
		assertEquals(org.overlaplens.util.Software.running().toJson(), root.get("software"));
		// the same run gives the same file, byte for byte - also from estimate's matches.csv, whose residual_px and
		// inlier columns fit ignores
		final StringBuilder withFitColumns = new StringBuilder();
		final List<String> lines = Files.readAllLines(csv);
		withFitColumns.append(lines.get(0)).append(",residual_px,inlier\n");
		for (final String l : lines.subList(1, lines.size())) withFitColumns.append(l).append(",0.25,true\n");
		final Path csv2 = dir.resolve("estimate-matches.csv");
		Files.write(csv2, withFitColumns.toString().getBytes(java.nio.charset.StandardCharsets.UTF_8));
		final Path out2 = dir.resolve("out2");
		assertEquals("0", run("fit", csv2.toString(), "--tile-size", w + "," + w, "--out", out2.toString(),
			"--sweep-dx", "-10:10:5", "--sweep-dy", "-5:5:5")[0]);
		assertEquals(new String(Files.readAllBytes(out.resolve("result.json"))),
			new String(Files.readAllBytes(out2.resolve("result.json"))));
	}

	@Test
	void badInputsGiveOneLine(@TempDir final Path dir) throws Exception {
		final Path csv = dir.resolve("few.csv");
		Files.write(csv, ("tile_a,x_a,y_a,tile_b,x_b,y_b\nA,10,10,B,5,5\nA,20,20,B,15,15\n").getBytes("UTF-8"));
		String[] r = run("fit", csv.toString(), "--tile-size", "100,100", "--out", dir.resolve("o").toString());
		assertEquals("1", r[0]);
		assertTrue(r[2].contains("too few matches") && r[2].contains("('B', 'A') has 2"), r[2]);
		assertEquals(1, r[2].trim().split("\n").length, r[2]);
		r = run("fit", csv.toString(), "--tile-size", "100", "--out", dir.resolve("o").toString());
		assertEquals("1", r[0]);
		assertTrue(r[2].contains("--tile-size"), r[2]);
		r = run("fit", csv.toString(), "--tile-size", "10,10", "--out", dir.resolve("o").toString());
		assertTrue(r[2].contains("outside the 10x10 tile"), r[2]);
		// the hunt: one match among many far outside the tile passed under the 5% rule
		final StringBuilder many = new StringBuilder("tile_a,x_a,y_a,tile_b,x_b,y_b\n");
		for (int i = 0; i < 40; i++) many.append("A,").append(60 + i % 30).append(',').append(2 * i + 5).append(",B,")
			.append(i % 30 + 5).append(',').append(2 * i + 5).append('\n');
		many.append("A,1000000,50,B,20,50\n");
		final Path far = dir.resolve("far.csv");
		Files.write(far, many.toString().getBytes("UTF-8"));
		r = run("fit", far.toString(), "--tile-size", "100,100", "--out", dir.resolve("o").toString());
		assertEquals("1", r[0]);
		assertTrue(r[2].contains("A(1000000.0,50.0) ~ B(20.0,50.0) lies far outside the 100x100 tile"), r[2]);
		assertEquals(1, r[2].trim().split("\n").length, r[2]);
		r = run("fit", csv.toString(), "--tile-size", "100,100", "--tile-model", "warp", "--out", dir.toString());
		assertEquals("1", r[0]);
		assertFalse(Files.exists(dir.resolve("o")));
	}

	@Test
	void aRerunReplacesOnlyItsOwnResultAndOptionsAreBounded(@TempDir final Path dir) throws Exception {
		final Path csv = dir.resolve("few.csv");
		Files.write(csv, ("tile_a,x_a,y_a,tile_b,x_b,y_b\nA,10,10,B,5,5\n").getBytes("UTF-8"));
		final Path out = dir.resolve("o");
		Files.createDirectories(out);
		Files.write(out.resolve("result.json"), "{\"mine\": true}".getBytes("UTF-8"));
		String[] r = run("fit", csv.toString(), "--tile-size", "100,100", "--out", out.toString());
		assertEquals("1", r[0]);
		assertTrue(r[2].contains("result.json") && r[2].contains("was not written by an earlier fit run"), r[2]);
		assertEquals("{\"mine\": true}", new String(Files.readAllBytes(out.resolve("result.json")), "UTF-8"));
		for (final String[] bad : new String[][] { { "--folds", "1000000" }, { "--sweep-dx", "0:1:1e-300" },
			{ "--sweep-dx", "-5000:5000:1", "--sweep-dy", "-1000:1000:1" }, { "--lambda", "NaN" } })
		{
			final String[] base = { "fit", csv.toString(), "--tile-size", "100,100", "--out", dir.resolve("b").toString() };
			final String[] all = java.util.Arrays.copyOf(base, base.length + bad.length);
			System.arraycopy(bad, 0, all, base.length, bad.length);
			r = run(all);
			assertEquals("1", r[0]);
			assertTrue(r[2].contains(bad[0]), r[2]);
			assertFalse(Files.exists(dir.resolve("b")));
		}
	}
}
