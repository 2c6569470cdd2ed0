package org.overlaplens.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.fit.SyntheticMatches;
import org.overlaplens.io.MatchesCsv;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.trakem2.TrakEM2ProjectCreator;
import org.overlaplens.util.AtomicFiles;

import ij.ImagePlus;
import ij.io.FileSaver;
import ij.process.ByteProcessor;
import ij.process.ColorProcessor;

/**
 * Bad input to apply, fit, features and synth (estimate: {@link EstimateCommandTest}): exit 1, one line
 * on stderr naming the file and the problem, a stack trace only with --debug, no output, inputs untouched.
 */
class MainTest {

	@TempDir
	Path dir;
	Path project, result, csv, image, aFile;

	@BeforeEach
	void setUp() throws IOException {
		project = dir.resolve("project.xml");
		AtomicFiles.write(project, TrakEM2ProjectCreator.encode("p", Arrays.asList(
			new TrakEM2ProjectCreator.NewPatch("a", "a.tif", 640, 480, 0, 0, 255, 0, 0),
			new TrakEM2ProjectCreator.NewPatch("b", "b.tif", 640, 480, 0, 0, 255, 580, 0))));
		result = write("result.json", "{\"model\": {\"type\": \"division\", \"K\": 5e-8, \"center\": [330, 250], " +
			"\"tile_size\": [640, 480]}}");
		final SyntheticMatches s = SyntheticMatches.report(1024);
		csv = dir.resolve("matches.csv");
		AtomicFiles.write(csv, MatchesCsv.encode(s.matches(RadialDivisionModel.division(1024, 1024, 1.2e-8, 530, 500), 200, 0.3, 0, 5)));
		image = dir.resolve("img.tif");
		final ByteProcessor bp = new ByteProcessor(96, 80);
		for (int y = 0; y < 80; y++) for (int x = 0; x < 96; x++) bp.set(x, y, (x * 7 + y * 13 + x * y) % 251);
		assertTrue(new FileSaver(new ImagePlus("i", bp)).saveAsTiff(image.toString()));
		aFile = write("a-file", "x");
	}

	private Path write(final String name, final String text) throws IOException {
		final Path p = dir.resolve(name);
		Files.write(p, text.getBytes(StandardCharsets.UTF_8));
		return p;
	}

	private Map<String, byte[]> snapshot() throws IOException {
		return EstimateCommandTest.snapshot(dir);
	}

	/**
	 * Runs the command, expects a refusal mentioning every given text, and that no file appeared or
	 * changed in the test folder (outputs go there too, so none may be left).
	 */
	private String refused(final List<String> mentions, final String... args) throws IOException {
		final Map<String, byte[]> before = snapshot();
		final EstimateCommandTest.Outcome r = EstimateCommandTest.run(args);
		assertEquals(1, r.rc, String.join(" ", args) + ": " + r.err);
		final String e = r.err.trim();
		assertEquals(1, e.split("\n").length, "one line: " + e);
		assertTrue(e.startsWith("overlap-lens " + args[0] + ": "), e);
		for (final String m : mentions) assertTrue(e.contains(m), "'" + m + "' in: " + e);
		assertFalse(e.contains("internal error") || e.contains("Exception") || e.contains("\tat "), e);
		final Map<String, byte[]> after = snapshot();
		assertEquals(before.keySet(), after.keySet(), "files appeared or vanished");
		for (final String k : before.keySet()) assertArrayEquals(before.get(k), after.get(k), k + " modified");
		final String[] dbg = Arrays.copyOf(args, args.length + 1);
		dbg[args.length] = "--debug";
		final EstimateCommandTest.Outcome d = EstimateCommandTest.run(dbg);
		assertEquals(1, d.rc);
		assertTrue(d.err.contains("\tat "), "stack trace with --debug: " + d.err);
		for (final String k : before.keySet()) assertArrayEquals(before.get(k), snapshot().get(k), k + " modified");
		return e;
	}

	private String refused(final String mentions, final String... args) throws IOException {
		return refused(Arrays.asList(mentions), args);
	}

	private String apply(final String mentions, final Path resultJson) throws IOException {
		return refused(Arrays.asList(resultJson.toString(), mentions), "apply", project.toString(), "--model",
			resultJson.toString(), "--out", dir.resolve("out.xml").toString());
	}

	@Test
	void applyRefusesBadResults() throws IOException {
		apply("no \"model\"", write("r1.json", "{\"offsets\": {}}"));
		apply("no \"model\"", write("r2.json", "[1, 2]"));
		apply("not valid JSON", write("r3.json", "{\"model\": "));
		apply("not valid JSON", write("r4.json", "\u0000\u0001binary"));
		apply("K", write("r5.json", "{\"model\": {\"type\": \"division\", \"K\": \"big\", \"center\": [330, 250], " +
			"\"tile_size\": [640, 480]}}"));
		apply("center", write("r6.json", "{\"model\": {\"type\": \"division\", \"K\": 5e-8, \"center\": 3, " +
			"\"tile_size\": [640, 480]}}"));
		apply("tile_size", write("r7.json", "{\"model\": {\"type\": \"division\", \"K\": 5e-8, \"center\": [330, 250], " +
			"\"tile_size\": [\"a\", 480]}}"));
		apply("type", write("r8.json", "{\"model\": {\"type\": 7, \"K\": 5e-8, \"center\": [330, 250], " +
			"\"tile_size\": [640, 480]}}"));
		apply("model", write("r9.json", "{\"model\": \"division\"}"));
		apply("folds", write("r10.json", "{\"model\": {\"type\": \"division\", \"K\": 1e-4, \"center\": [320, 240], " +
			"\"tile_size\": [640, 480]}}"));
		apply("no such file", dir.resolve("missing.json"));
	}

	@Test
	void applyRefusesBadOutputs() throws IOException {
		refused("is the input project", "apply", project.toString(), "--model", result.toString(), "--out", dir
			.resolve(".").resolve("project.xml").toString());
		refused("a-file", "apply", project.toString(), "--model", result.toString(), "--out", aFile.resolve("out.xml")
			.toString());
		refused("is the --model file", "apply", project.toString(), "--model", result.toString(), "--out", result.toString());
		final Path gz = write("p.xml.gz", new String(Files.readAllBytes(project), StandardCharsets.ISO_8859_1));
		refused(Arrays.asList("p.xml.gz", "gzip"), "apply", gz.toString(), "--model", result.toString(), "--out", dir
			.resolve("o.xml").toString());
	}

	@Test
	void applyKeepsUnknownTransformsVerbatim() throws IOException {
		final String xml = new String(Files.readAllBytes(project), StandardCharsets.ISO_8859_1);
		final String unknown = "<ict_transform class=\"org.example.WobbleTransform\" data=\"1 2 3 &amp; x\" />";
		final int at = xml.lastIndexOf("</t2_patch>");
		final Path with = write("unknown.xml", xml.substring(0, at) + "\t" + unknown + "\n\t\t\t" + xml.substring(at));
		final Path out = dir.resolve("corrected.xml");
		final EstimateCommandTest.Outcome r = EstimateCommandTest.run("apply", with.toString(), "--model", result
			.toString(), "--out", out.toString());
		assertEquals(0, r.rc, r.err);
		final String text = new String(Files.readAllBytes(out), StandardCharsets.ISO_8859_1);
		assertTrue(text.contains(unknown), "the unknown transform is kept verbatim");
		assertTrue(r.out.contains("warning: patch 6 (b) keeps its coordinate transform and is not corrected"), r.out);
		assertTrue(r.out.contains("corrected 1 of 2 patches"), r.out);
		// and the project that holds it is still untouched
		assertTrue(new String(Files.readAllBytes(with), StandardCharsets.ISO_8859_1).contains(unknown));
	}

	@Test
	void fitRefusesBadMatches() throws IOException {
		final String head = "tile_a,x_a,y_a,tile_b,x_b,y_b\n";
		final String[] bad = { "A,10,NaN,B,5,5\n", "A,10,10,B,5\n", "A,ten,10,B,5,5\n", "A,1e999,10,B,5,5\n",
			"A,10,10,B,5,5,7\n", "\u0000\u00ff\u0001\n" };
		for (int i = 0; i < bad.length; i++) {
			final Path f = write("bad" + i + ".csv", head + "A,20,20,B,15,15\n" + bad[i]);
			refused(Arrays.asList(f.toString()), "fit", f.toString(), "--tile-size", "100,100", "--out", dir.resolve("o")
				.toString());
		}
		final Path empty = write("empty.csv", "");
		refused(empty.toString(), "fit", empty.toString(), "--tile-size", "100,100", "--out", dir.resolve("o")
			.toString());
		final Path headerOnly = write("header.csv", head);
		refused(Arrays.asList(headerOnly.toString(), "no matches"), "fit", headerOnly.toString(), "--tile-size",
			"100,100", "--out", dir.resolve("o").toString());
		// too few: how many found, how many needed, which pair
		final Path few = write("few.csv", head + "A,10,10,B,5,5\nA,20,20,B,15,15\n");
		refused(Arrays.asList(few.toString(), "has 2", "3 needed", "'B', 'A'"), "fit", few.toString(), "--tile-size",
			"100,100", "--out", dir.resolve("o").toString());
	}

	@Test
	void fitRefusesBadOutputs() throws IOException {
		refused(csv.toString(), "fit", csv.toString(), "--tile-size", "1024,1024", "--out", csv.toString());
		refused("a-file", "fit", csv.toString(), "--tile-size", "1024,1024", "--out", aFile.resolve("o").toString());
		refused("--sweep-dx", "fit", csv.toString(), "--tile-size", "1024,1024", "--out", dir.resolve("o").toString(),
			"--sweep-dx", "1:x:2", "--sweep-dy", "0:0:1");
		// (a fit that folds or diverges is refused in LensEstimator: LensEstimatorTest; a folding model in a
		// result.json is refused by apply: applyRefusesBadResults)
	}

	@Test
	void featuresRefusesBadImagesAndOutputs() throws IOException {
		final Path junk = write("junk.tif", "II*\u0000garbage that is no TIFF");
		refused(junk.toString(), "features", junk.toString(), "--out", dir.resolve("f.csv").toString());
		final Path txt = write("notes.png", "hello");
		refused(txt.toString(), "features", txt.toString(), "--out", dir.resolve("f.csv").toString());
		final Path rgb = dir.resolve("rgb.tif");
		assertTrue(new FileSaver(new ImagePlus("c", new ColorProcessor(64, 64))).saveAsTiff(rgb.toString()));
		refused(Arrays.asList(rgb.toString(), "colour"), "features", rgb.toString(), "--out", dir.resolve("f.csv")
			.toString());
		refused(image.toString(), "features", image.toString(), "--out", image.toString());
		refused("a-file", "features", image.toString(), "--out", aFile.resolve("f.csv").toString());
		refused(Arrays.asList(image.toString(), "slice 3"), "features", image.toString(), "--slice", "3", "--out", dir
			.resolve("f.csv").toString());
	}

	@Test
	void synthRefusesAnUnwritableFolder() throws IOException {
		refused("a-file", "synth", "--out", aFile.resolve("m").toString(), "--tile", "128");
		refused("a-file", "synth", "--out", aFile.toString(), "--tile", "128");
	}

	@Test
	void badUsageIsOneLineThatPointsToHelp() {
		for (final String[] args : new String[][] { { "fit", "m.csv", "--out", "x" }, { "estimate", "--out", "x" }, {
			"bogus" }, { "apply", "p.xml", "--model" } })
		{
			final EstimateCommandTest.Outcome r = EstimateCommandTest.run(args);
			assertEquals(2, r.rc, String.join(" ", args));
			assertEquals(1, r.err.trim().split("\n").length, "one line: " + r.err);
			assertTrue(r.err.contains("--help"), r.err);
			assertFalse(r.err.contains("Usage:"), r.err);
		}
		final EstimateCommandTest.Outcome help = EstimateCommandTest.run("estimate", "--help");
		assertEquals(0, help.rc);
		assertTrue(help.out.contains("--sweep-dx"), "every command prints --help");
	}

	/** issue 17: no command at all is bad usage (exit 2) with the usage, not a silent success. */
	@Test
	void noArgumentsPrintsTheUsageAndExits2() {
		final EstimateCommandTest.Outcome r = EstimateCommandTest.run();
		assertEquals(2, r.rc, r.out + r.err);
		assertTrue(r.err.startsWith("Usage: overlap-lens"), r.err);
		assertTrue(r.err.contains("estimate") && r.err.contains("apply"), "lists the commands: " + r.err);
	}

	/** issue 17: a mistyped option or command gets picocli's suggestions, on the one line. */
	@Test
	void typosGetDidYouMean() {
		EstimateCommandTest.Outcome r = EstimateCommandTest.run("estimate", "p.xml", "--out", "o", "--thread", "2");
		assertEquals(2, r.rc);
		assertEquals(1, r.err.trim().split("\n").length, r.err);
		assertTrue(r.err.contains("'--thread'") && r.err.contains("did you mean --threads?"), r.err);
		r = EstimateCommandTest.run("estimat", "p.xml");
		assertEquals(2, r.rc);
		assertTrue(r.err.contains("did you mean estimate"), r.err);
		// nothing close: no suggestion
		r = EstimateCommandTest.run("estimate", "p.xml", "--out", "o", "--zzzzzz");
		assertEquals(2, r.rc);
		assertFalse(r.err.contains("did you mean"), r.err);
	}

	/** issue 16: --version names the build as result.json's "software" does, also outside a jar. */
	@Test
	void versionIsTheSoftwareOfResultJson() {
		final EstimateCommandTest.Outcome r = EstimateCommandTest.run("--version");
		assertEquals(0, r.rc);
		final org.overlaplens.util.Software s = org.overlaplens.util.Software.running();
		assertEquals(s.describe(), r.out.trim());
		assertFalse(r.out.contains("development build") || r.out.contains("unknown (commit"), r.out);
		assertTrue(r.out.contains(s.version) && r.out.contains(s.commit), r.out);
	}

	@Test
	void internalErrorsAdviseDebugOnlyWithoutIt() {
		final RuntimeException bug = new NegativeArraySizeException("-5");
		assertTrue(Main.message(bug, false).contains("rerun with --debug"));
		assertFalse(Main.message(bug, true).contains("rerun with --debug"), Main.message(bug, true));
	}
}
