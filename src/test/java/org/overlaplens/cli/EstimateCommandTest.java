package org.overlaplens.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.TreeMap;
import java.util.stream.Stream;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.util.Json;
import org.overlaplens.pipeline.SynthPipeline;

import ij.IJ;
import ij.ImagePlus;
import ij.ImageStack;
import ij.io.FileSaver;
import ij.process.ByteProcessor;
import ij.process.ColorProcessor;

/**
 * Every bad input of issue 8 given to {@code estimate}: one line on stderr naming the file and the
 * problem, exit 1, a stack trace only with --debug, no result.json or corrected.xml, inputs untouched.
 * Plus: the same bytes for any thread count and run, and stack slices read as the slice.
 */
class EstimateCommandTest {

	@TempDir
	static Path shared;
	static Path montage, project;
	static String xml;

	@TempDir
	Path dir;

	@BeforeAll
	static void synth() throws IOException {
		final SynthPipeline.Options o = new SynthPipeline.Options();
		o.out = shared.resolve("m");
		o.tile = 512;
		o.threads = 2;
		montage = SynthPipeline.run(o).folder;
		project = montage.resolve(SynthPipeline.PROJECT);
		xml = new String(Files.readAllBytes(project), StandardCharsets.ISO_8859_1);
	}

	static final class Outcome {
		int rc;
		String out, err;
	}

	static Outcome run(final String... args) {
		final StringWriter out = new StringWriter(), err = new StringWriter();
		final Outcome r = new Outcome();
		r.rc = Main.run(args, new PrintWriter(out, true), new PrintWriter(err, true));
		r.out = out.toString();
		r.err = err.toString();
		return r;
	}

	/** Every file of the montage folder (inputs) with its bytes. */
	static Map<String, byte[]> snapshot(final Path folder) throws IOException {
		final Map<String, byte[]> m = new TreeMap<>();
		try (Stream<Path> s = Files.walk(folder)) {
			for (final Path p : (Iterable<Path>) s::iterator)
				if (Files.isRegularFile(p)) m.put(folder.relativize(p).toString(), Files.readAllBytes(p));
		}
		return m;
	}

	private Path variant(final String name, final String text) throws IOException {
		final Path p = montage.resolve(name);
		Files.write(p, text.getBytes(StandardCharsets.ISO_8859_1));
		return p;
	}

	/** Runs estimate on the project and checks every promise of a refusal; returns the message. */
	private String refused(final Path projectFile, final String mentions, final String... extra) throws IOException {
		final Map<String, byte[]> before = snapshot(montage);
		final Path out = dir.resolve("out-" + projectFile.getFileName());
		final String[] args = new String[3 + extra.length + 1];
		args[0] = "estimate";
		args[1] = projectFile.toString();
		args[2] = "--out=" + out;
		args[3] = "--threads=1";
		System.arraycopy(extra, 0, args, 4, extra.length);
		final Outcome r = run(args);
		assertEquals(1, r.rc, r.err);
		final String e = r.err.trim();
		assertEquals(1, e.split("\n").length, "one line: " + e);
		assertTrue(e.startsWith("overlap-lens estimate: "), e);
		assertTrue(e.toLowerCase().contains(mentions.toLowerCase()), "'" + mentions + "' in: " + e);
		assertFalse(e.contains("internal error") || e.contains("Exception") || e.contains("\tat "), e);
		assertFalse(Files.exists(out.resolve("result.json")), "result.json after a failed run");
		assertFalse(Files.exists(out.resolve("corrected.xml")), "corrected.xml after a failed run");
		final Map<String, byte[]> after = snapshot(montage);
		assertEquals(before.keySet(), after.keySet());
		for (final String k : before.keySet()) assertArrayEquals(before.get(k), after.get(k), k + " modified");
		// the same failure with --debug shows where
		final String[] dbg = new String[args.length + 1];
		System.arraycopy(args, 0, dbg, 0, args.length);
		dbg[args.length] = "--debug";
		final Outcome d = run(dbg);
		assertEquals(1, d.rc);
		assertTrue(d.err.contains("\tat org.overlaplens."), "stack trace with --debug: " + d.err);
		return e;
	}

	/** A refusal whose message names the project file. */
	private String refusedNaming(final Path projectFile, final String mentions, final String... extra) throws IOException {
		final String e = refused(projectFile, mentions, extra);
		assertTrue(e.contains(projectFile.toString()), "names " + projectFile + ": " + e);
		return e;
	}

	private static String replaceNth(final String s, final String what, final String with, final int n) {
		int at = -1;
		for (int i = 0; i <= n; i++) at = s.indexOf(what, at + 1);
		if (at < 0) throw new IllegalArgumentException(what + " #" + n);
		return s.substring(0, at) + with + s.substring(at + what.length());
	}

	@Test
	void malformedProjects() throws IOException {
		refusedNaming(variant("truncated.xml", xml.substring(0, xml.length() / 2)), "truncated");
		final byte[] junk = new byte[3000];
		new Random(5).nextBytes(junk);
		final Path bin = montage.resolve("binary.xml");
		Files.write(bin, junk);
		refusedNaming(bin, "XML");
		refusedNaming(variant("nodoctype.xml", xml.replaceFirst("(?s)<!DOCTYPE.*?\\] >", "")), "DOCTYPE");
		refusedNaming(variant("nolayerset.xml", xml.replace("t2_layer_set", "t2_layer_sett")), "t2_layer_set");
		refusedNaming(variant("nowidth.xml", replaceNth(xml, "o_width=\"512\"", "", 1)), "o_width");
		refusedNaming(variant("noheight.xml", replaceNth(xml, "o_height=\"512\"", "", 0)), "o_height");
		refusedNaming(variant("transform5.xml", xml.replaceFirst("(matrix\\(1.0,0.0,0.0,1.0,461\\.[0-9]*),[-0-9.]*\\)",
			"$1)")), "transform");
		refusedNaming(variant("transformjunk.xml", replaceNth(xml, "matrix(1.0,0.0,0.0,1.0,0.0,0.0)",
			"matrix(1.0,0.0,0.0,1.0,zero,0.0)", 1)), "transform");
		refusedNaming(variant("nopatches.xml", xml.replaceAll("(?s)<t2_patch.*?</t2_patch>", "")), "no patches");
		final Path gz = montage.resolve("plain.xml.gz");
		Files.write(gz, xml.getBytes(StandardCharsets.ISO_8859_1));
		refusedNaming(gz, "gzip");
		final Path gzBad = montage.resolve("broken.xml.gz");
		Files.write(gzBad, new byte[] { 0x1f, (byte) 0x8b, 8, 0, 1, 2, 3 });
		refusedNaming(gzBad, "gzip");
		refusedNaming(montage.resolve("missing.xml"), "no such file");
	}

	@Test
	void badChoiceOfTilesOrLayer() throws IOException {
		refusedNaming(project, "out of range", "--tiles", "0,7");
		refusedNaming(project, "out of range", "--tiles", "-1,0");
		refusedNaming(project, "no layer with z=5", "--layer", "5");
		// tile r0_c1 far away: tiles 0 and 1 share nothing
		final String far = xml.replaceFirst("matrix\\(1.0,0.0,0.0,1.0,461\\.[0-9]*,", "matrix(1.0,0.0,0.0,1.0,4000.0,");
		final String e = refusedNaming(variant("apart.xml", far), "do not overlap", "--tiles", "0,1");
		assertTrue(e.contains("0,1"), e);
		refused(project, "--tiles", "--tiles", "0,0");
		refused(project, "--tiles", "--tiles", "2");
	}

	@Test
	void badImages() throws IOException {
		refused(variant("noimage.xml", xml.replace("tile_r0_c1.tif", "gone.tif")), "gone.tif: no such");
		final Path junk = montage.resolve("junk.tif");
		final byte[] b = new byte[4096];
		new Random(3).nextBytes(b);
		Files.write(junk, b);
		refused(variant("junk.xml", xml.replace("tile_r0_c1.tif", "junk.tif")), "junk.tif");
		// a TIFF header that promises more than the file holds
		final byte[] tif = Files.readAllBytes(montage.resolve("tile_r1_c0.tif"));
		Files.write(montage.resolve("short.tif"), java.util.Arrays.copyOf(tif, tif.length / 3));
		refused(variant("short.xml", xml.replace("tile_r1_c0.tif", "short.tif")), "short.tif: is truncated");
		// size differs from o_width/o_height
		final String small = xml.replace("o_width=\"512\"", "o_width=\"500\"").replace("o_height=\"512\"",
			"o_height=\"500\"").replace("width=\"512.0\"", "width=\"500.0\"");
		refused(variant("small.xml", small), "is 512 x 512 px but the project says o_width x o_height = 500 x 500");
		// RGB is refused (see README: grey weights are the user's choice, not ours)
		final ImagePlus grey = IJ.openImage(montage.resolve("tile_r0_c0.tif").toString());
		final ColorProcessor rgb = (ColorProcessor) grey.getProcessor().convertToRGB();
		assertTrue(new FileSaver(new ImagePlus("rgb", rgb)).saveAsTiff(montage.resolve("rgb.tif").toString()));
		refused(variant("rgb.xml", xml.replace("tile_r0_c0.tif", "rgb.tif")), "colour");
		// a slice that the stack does not have
		saveStack(montage.resolve("stack2.tif"), grey, grey);
		refused(variant("slice9.xml", xml.replace("tile_r0_c0.tif", "stack2.tif-----#slice=9")), "slice 9");
	}

	private static void saveStack(final Path file, final ImagePlus... slices) {
		final ImageStack s = new ImageStack(slices[0].getWidth(), slices[0].getHeight());
		for (final ImagePlus i : slices) s.addSlice(i.getProcessor().duplicate());
		assertTrue(new FileSaver(new ImagePlus("stack", s)).saveAsTiffStack(file.toString()));
	}

	@Test
	void stackSlicesAreReadAsThatSlice() throws Exception {
		final ImagePlus t0 = IJ.openImage(montage.resolve("tile_r0_c0.tif").toString());
		final ImagePlus t1 = IJ.openImage(montage.resolve("tile_r0_c1.tif").toString());
		final ByteProcessor flat = new ByteProcessor(t0.getWidth(), t0.getHeight());
		flat.setValue(77);
		flat.fill();
		final ImagePlus other = new ImagePlus("flat", flat);
		saveStack(montage.resolve("s_a.tif"), t0, other); // tile 0 is slice 1
		saveStack(montage.resolve("s_b.tif"), other, other, t1); // tile 1 is slice 3
		final Path stacked = variant("stacked.xml", xml.replace("tile_r0_c0.tif", "s_a.tif-----#slice=1").replace(
			"tile_r0_c1.tif", "s_b.tif-----#slice=3"));
		final Path a = dir.resolve("plain"), b = dir.resolve("stacked");
		assertEquals(0, run("estimate", project.toString(), "--out", a.toString(), "--threads", "1").rc);
		final Outcome r = run("estimate", stacked.toString(), "--out", b.toString(), "--threads", "1");
		assertEquals(0, r.rc, r.err);
		assertEquals(model(a), model(b), "the same pixels give the same model");
		// and a wrong slice is not silently the same image
		final Path wrong = variant("wrongslice.xml", xml.replace("tile_r0_c1.tif", "s_b.tif-----#slice=2"));
		final Outcome w = run("estimate", wrong.toString(), "--out", dir.resolve("w").toString(), "--threads", "1");
		assertEquals(1, w.rc, "a flat slice has no features to match");
	}

	@SuppressWarnings("unchecked")
	private static Object model(final Path out) throws Exception {
		final Map<String, Object> r = (Map<String, Object>) Json.parse(new String(Files.readAllBytes(out.resolve(
			"result.json")), StandardCharsets.UTF_8));
		return Json.write(r.get("model"));
	}

	@Test
	void tooFewMatchesSaysWhichOverlapLacksThem() throws IOException {
		final ByteProcessor flat = new ByteProcessor(512, 512);
		flat.setValue(100);
		flat.fill();
		assertTrue(new FileSaver(new ImagePlus("flat", flat)).saveAsTiff(montage.resolve("flat.tif").toString()));
		final String e = refusedNaming(variant("flat.xml", xml.replace("tile_r1_c1.tif", "flat.tif")), "votes");
		assertTrue(e.contains("tile_r1_c1") && e.contains("0 of 0 votes agree") && e.contains("a pair is reliable with at least"), e);
	}

	@Test
	void outputThatIsTheInputOrCannotBeWritten() throws IOException {
		final Map<String, byte[]> before = snapshot(montage);
		Outcome r = run("estimate", project.toString(), "--out", project.toString());
		assertEquals(1, r.rc);
		assertTrue(r.err.contains("is the input project"), r.err);
		// a project called corrected.xml (or result.json) in DIR would be replaced by the outputs
		final Path named = variant("corrected.xml", xml);
		final byte[] mine = Files.readAllBytes(named);
		r = run("estimate", named.toString(), "--out", montage.toString());
		assertEquals(1, r.rc, "the project would be overwritten by DIR/corrected.xml");
		assertTrue(r.err.trim().split("\n").length == 1 && r.err.contains("corrected.xml"), r.err);
		assertArrayEquals(mine, Files.readAllBytes(named));
		Files.delete(named);
		final Path file = dir.resolve("a-file");
		Files.write(file, new byte[] { 1 });
		r = run("estimate", project.toString(), "--out", file.resolve("sub").toString());
		assertEquals(1, r.rc);
		assertEquals(1, r.err.trim().split("\n").length, r.err);
		assertTrue(r.err.contains("a-file") && !r.err.contains("internal error"), r.err);
		r = run("estimate", project.toString(), "--out", file.toString());
		assertEquals(1, r.rc);
		assertTrue(r.err.contains(file.toString()) && r.err.trim().split("\n").length == 1, r.err);
		final Map<String, byte[]> after = snapshot(montage);
		for (final String k : before.keySet()) assertArrayEquals(before.get(k), after.get(k), k);
	}

	/** issue 17: a mistyped project makes no output folder; a folder that cannot be made says why. */
	@Test
	void aMistypedProjectMakesNoFolderAndOutErrorsSayWhy() throws IOException {
		final Path out = dir.resolve("new").resolve("out");
		Outcome r = run("estimate", montage.resolve("projetc.xml").toString(), "--out", out.toString());
		assertEquals(1, r.rc);
		assertTrue(r.err.contains("projetc.xml: cannot read: no such file"), r.err);
		assertFalse(Files.exists(dir.resolve("new")), "no output folder for a run that could not start");
		final Path file = dir.resolve("a-file");
		Files.write(file, new byte[] { 1 });
		r = run("estimate", project.toString(), "--out", file.resolve("sub").toString(), "--threads", "1");
		assertEquals(1, r.rc);
		assertTrue(r.err.contains(file + " exists and is not a folder"), r.err);
	}

	/** issue 16: --list-tiles prints the layer's patches and estimates nothing (no --out needed, none made). */
	@Test
	void listTilesPrintsThePatchesAndEstimatesNothing() throws IOException {
		final Map<String, byte[]> before = snapshot(montage);
		final Outcome r = run("estimate", project.toString(), "--list-tiles");
		assertEquals(0, r.rc, r.err);
		final String[] lines = r.out.trim().split("\n");
		assertTrue(lines[0].startsWith(project.getFileName() + ": layer z=0, 4 patches"), r.out);
		assertTrue(lines[1].matches("index\\s+oid\\s+file\\s+x\\s+y\\s+width\\s+height\\s+title"), lines[1]);
		assertTrue(lines[2].matches("0\\s+\\S+\\s+tile_r0_c0.tif\\s+0\\s+0\\s+512\\s+512\\s+tile_r0_c0"), lines[2]);
		assertTrue(lines[6].startsWith("Figure 1 and Table 2 would use indices 0,1,2,3"), lines[6]);
		assertEquals(before.keySet(), snapshot(montage).keySet(), "no file written");
		// without --list-tiles, --out is still required (bad usage)
		final Outcome u = run("estimate", project.toString());
		assertEquals(2, u.rc);
		assertTrue(u.err.contains("--out"), u.err);
	}

	/** --tiles by oid and file name picks the same tiles as by index: the same result. */
	@Test
	void tilesByOidAndFileNameAreTheTilesByIndex() throws IOException {
		final String[] lines = run("estimate", project.toString(), "--list-tiles").out.trim().split("\n");
		final String oid1 = lines[3].trim().split("\\s+")[1];
		final Path a = dir.resolve("a"), b = dir.resolve("b");
		assertEquals(0, run("estimate", project.toString(), "--out", a.toString(), "--tiles", "0,1", "--threads", "1").rc);
		final Outcome r = run("estimate", project.toString(), "--out", b.toString(), "--tiles", "tile_r0_c0.tif,oid:" +
			oid1, "--threads", "1");
		assertEquals(0, r.rc, r.err);
		try {
			assertEquals(model(a), model(b));
		}
		catch (final Exception e) {
			throw new AssertionError(e);
		}
	}

	@Test
	void aRejectedReRunLeavesTheFolderByteIdentical() throws Exception {
		final Path out = dir.resolve("o");
		final Outcome ok = run("estimate", project.toString(), "--out", out.toString(), "--threads", "1");
		assertEquals(0, ok.rc);
		assertTrue(Files.exists(out.resolve("result.json")));
		// issue 15: the verdict is printed last, its decision first, as result.json has it
		final String[] lines = ok.out.trim().split("\n");
		final String last = lines[lines.length - 1].startsWith("  next step: ") ? lines[lines.length - 2] :
			lines[lines.length - 1];
		@SuppressWarnings("unchecked")
		final Map<String, Object> verdict = (Map<String, Object>) ((Map<String, Object>) Json.parse(
			new String(Files.readAllBytes(out.resolve("result.json")), StandardCharsets.UTF_8))).get("verdict");
		assertTrue(last.startsWith("verdict: " + verdict.get("decision") + " ("), ok.out);
		// issue 27: each of these was refused only after the earlier outputs were deleted
		final Map<String, byte[]> before = outputs(out);
		for (final String[] bad : new String[][] { { "--layer", "3" }, { "--offset-tolerance=600" },
			{ "--analysis-window=600" }, { "--layer=7" }, { "--tiles=oid:99" }, { "--objective", "paper", "--model",
				"polynomial" } })
		{
			final String[] args = new String[4 + bad.length];
			args[0] = "estimate";
			args[1] = project.toString();
			args[2] = "--out";
			args[3] = out.toString();
			System.arraycopy(bad, 0, args, 4, bad.length);
			final Outcome r = run(args);
			assertEquals(1, r.rc, String.join(" ", bad));
			assertEquals(1, r.err.trim().split("\n").length, r.err);
			final Map<String, byte[]> after = outputs(out);
			assertEquals(before.keySet(), after.keySet(), String.join(" ", bad));
			for (final String f : before.keySet()) assertArrayEquals(before.get(f), after.get(f), f + " after " + String
				.join(" ", bad));
		}
	}

	/**
	 * issue 27: a re-run into a folder, in a child JVM killed with destroyForcibly (kill -9) at three moments - as
	 * soon as it holds the folder's lock (a second run started then is refused naming the folder and the child's
	 * pid), when its first staged output appears, and when its staged corrected.xml appears - leaves the earlier
	 * outputs byte-identical (or, had it reached its commit, its own complete ones), and the next run succeeds
	 * without "has changed since" and without the killed run's staged files.
	 */
	@Test
	void aKilledReRunLeavesTheEarlierOutputsAndTheNextRunSucceeds() throws Exception {
		final Path out = dir.resolve("killed");
		final String[] earlier = { "estimate", project.toString(), "--out", out.toString(), "--threads", "1",
			"--model", "division" };
		for (int moment = 0; moment < 3; moment++) {
			assertEquals(0, run(earlier).rc, "moment " + moment + ": the run after a killed one");
			final Map<String, byte[]> before = outputs(out);
			final Path log = dir.resolve("child-" + moment + ".log");
			final Process child = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
				"-cp", System.getProperty("java.class.path"), "-Djava.awt.headless=true", Main.class.getName(), "estimate",
				project.toString(), "--out", out.toString(), "--threads", "1").redirectErrorStream(true).redirectOutput(log
					.toFile()).start();
			try {
				final String me = String.valueOf(child.pid());
				final long deadline = System.nanoTime() + 120_000_000_000L;
				while (true) {
					assertTrue(child.isAlive(), "the child ended before moment " + moment + ": " + new String(Files
						.readAllBytes(log), StandardCharsets.UTF_8));
					assertTrue(System.nanoTime() < deadline, "moment " + moment + " never came");
					final boolean locked = lockHolder(out).equals(me);
					final boolean staged = staged(out, me, null), xml = staged(out, me, "corrected.xml");
					if (moment == 0 && locked || moment == 1 && staged || moment == 2 && xml) break;
					Thread.sleep(moment == 0 ? 5 : 1);
				}
				if (moment == 0) {
					// two runs into one folder: the second refuses in one line naming the folder and the other pid
					final Outcome second = run("estimate", project.toString(), "--out", out.toString());
					assertEquals(1, second.rc);
					assertEquals("overlap-lens estimate: " + out + ": another overlap-lens run (pid " + me + ") is writing into this folder; wait for " +
						"it to end or choose another --out for this estimate", second.err.trim());
				}
			}
			finally {
				child.destroyForcibly().waitFor();
			}
			final Map<String, byte[]> after = outputs(out);
			after.keySet().removeIf(n -> n.endsWith(".tmp") || n.equals(".overlaplens-commit.json"));
			if (!Files.exists(out.resolve(".overlaplens-commit.json"))) {
				assertEquals(before.keySet(), after.keySet(), "moment " + moment);
				for (final String f : before.keySet()) assertArrayEquals(before.get(f), after.get(f), f + " at moment " +
					moment);
			}
		}
		assertEquals(0, run(earlier).rc);
		try (Stream<Path> s = Files.list(out)) {
			assertFalse(s.anyMatch(p -> p.getFileName().toString().endsWith(".tmp")), "no staged file left");
		}
	}

	/** The pid in the folder's lock file ("" when none). */
	private static String lockHolder(final Path out) {
		try {
			return new String(Files.readAllBytes(out.resolve(".overlaplens-lock")), StandardCharsets.US_ASCII).trim();
		}
		catch (final IOException e) {
			return "";
		}
	}

	/** Whether the child {@code pid} has a staged output (named {@code name}, or any). */
	private static boolean staged(final Path out, final String pid, final String name) throws IOException {
		try (Stream<Path> s = Files.list(out)) {
			return s.map(p -> p.getFileName().toString()).anyMatch(n -> n.endsWith(".overlaplens-" + pid + "-staged.tmp") &&
				(name == null || n.equals("." + name + ".overlaplens-" + pid + "-staged.tmp")));
		}
		catch (final java.nio.file.NoSuchFileException e) {
			return false;
		}
	}

	/** Every file of an output folder but its lock, with its bytes (mipmaps folders as empty entries). */
	static Map<String, byte[]> outputs(final Path folder) throws IOException {
		final Map<String, byte[]> m = new TreeMap<>();
		try (Stream<Path> s = Files.walk(folder)) {
			for (final Path p : (Iterable<Path>) s::iterator) {
				if (p.getFileName().toString().equals(".overlaplens-lock")) continue;
				m.put(folder.relativize(p).toString(), Files.isRegularFile(p) ? Files.readAllBytes(p) : new byte[0]);
			}
		}
		return m;
	}

	@Test
	void sameBytesForAnyThreadCountAndRun() throws IOException {
		// 1024 px tiles with offset errors: several SIFT rows per thread, a real offset correction
		final SynthPipeline.Options o = new SynthPipeline.Options();
		o.out = dir.resolve("m1024");
		o.tile = 1024;
		o.offsetError = 6;
		o.seed = 3;
		o.threads = 2;
		final Path p = SynthPipeline.run(o).project;
		final Path a = dir.resolve("t1"), b = dir.resolve("t2"), c = dir.resolve("t2again");
		assertEquals(0, run("estimate", p.toString(), "--out", a.toString(), "--threads", "1").rc);
		assertEquals(0, run("estimate", p.toString(), "--out", b.toString(), "--threads", "2").rc);
		assertEquals(0, run("estimate", p.toString(), "--out", c.toString(), "--threads", "2").rc);
		for (final String f : new String[] { "result.json", "corrected.xml", "matches.csv" }) {
			final byte[] one = Files.readAllBytes(a.resolve(f));
			assertArrayEquals(one, Files.readAllBytes(b.resolve(f)), f + ": --threads 1 vs 2");
			assertArrayEquals(one, Files.readAllBytes(c.resolve(f)), f + ": two runs");
		}
	}

	// issue 13: a rerun replaces only what estimate wrote; options bounded up front

	private static String mipmapsFolder(final Path xml) throws IOException {
		final java.util.regex.Matcher m = java.util.regex.Pattern.compile("mipmaps_folder=\"([^\"]+)\"").matcher(
			new String(Files.readAllBytes(xml), StandardCharsets.ISO_8859_1));
		assertTrue(m.find());
		return m.group(1);
	}

	@Test
	void aRerunReplacesOnlyFilesItWroteAndRefusesAnEditedCorrectedProject() throws IOException {
		final Path out = dir.resolve("e");
		assertEquals(0, run("estimate", project.toString(), "--out", out.toString(), "--threads", "2").rc);
		assertTrue(Files.isDirectory(out.resolve(mipmapsFolder(out.resolve("corrected.xml")))));
		assertTrue(Files.exists(out.resolve(".overlaplens-outputs.json")));
		// its own files: replaced
		final Outcome again = run("estimate", project.toString(), "--out", out.toString(), "--threads", "2");
		assertEquals(0, again.rc, again.err);
		// annotated in TrakEM2 since: refused up front, by a failing run too, and nothing changes
		Files.write(out.resolve("corrected.xml"), "<!-- my annotations -->\n".getBytes(StandardCharsets.ISO_8859_1),
			java.nio.file.StandardOpenOption.APPEND);
		final Map<String, byte[]> before = snapshot(out);
		for (final String[] extra : new String[][] { {}, { "--layer", "3" } }) {
			final String[] args = { "estimate", project.toString(), "--out", out.toString(), "--threads", "2" };
			final String[] all = java.util.Arrays.copyOf(args, args.length + extra.length);
			System.arraycopy(extra, 0, all, args.length, extra.length);
			final Outcome r = run(all);
			assertEquals(1, r.rc);
			assertTrue(r.err.contains(out.resolve("corrected.xml").toString()) && r.err.contains("has changed"), r.err);
			assertEquals(1, r.err.trim().split("\n").length, r.err);
			final Map<String, byte[]> after = snapshot(out);
			assertEquals(before.keySet(), after.keySet());
			for (final String k : before.keySet()) assertArrayEquals(before.get(k), after.get(k), k);
		}
	}

	@Test
	void theUsersOwnFilesInTheOutputFolderAreNeverReplaced() throws IOException {
		final Path out = dir.resolve("mine");
		Files.createDirectories(out);
		for (final String f : new String[] { "matches.csv", "report.html", "sweep.csv" })
			Files.write(out.resolve(f), ("my " + f).getBytes(StandardCharsets.UTF_8));
		final Map<String, byte[]> before = snapshot(out);
		final Outcome r = run("estimate", project.toString(), "--out", out.toString(), "--threads", "1");
		assertEquals(1, r.rc);
		assertTrue(r.err.contains("was not written by an earlier estimate run"), r.err);
		final Map<String, byte[]> after = snapshot(out);
		assertEquals(before.keySet(), after.keySet());
		for (final String k : before.keySet()) assertArrayEquals(before.get(k), after.get(k), k);
	}

	@Test
	void unboundedOptionsAreRefusedUpFrontNamingTheOption() {
		final String[][] cases = { { "--offset-tolerance", "30000" }, { "--folds", "1000000" },
			{ "--sweep-dx", "0:1:1e-300", "--sweep-dy", "0:0:1" }, { "--sweep-dx", "-5000:5000:1", "--sweep-dy",
				"-1000:1000:1" }, { "--lambda", "Infinity" }, { "--window", "1e300" },
			{ "--contrast-threshold", "-0.1" }, { "--contrast-threshold", "NaN" } };
		for (final String[] c : cases) {
			final Path out = dir.resolve("bounded");
			final String[] args = { "estimate", project.toString(), "--out", out.toString(), "--threads", "1" };
			final String[] all = java.util.Arrays.copyOf(args, args.length + c.length);
			System.arraycopy(c, 0, all, args.length, c.length);
			final long t0 = System.nanoTime();
			final Outcome r = run(all);
			assertEquals(1, r.rc, java.util.Arrays.toString(c));
			assertTrue(r.err.contains(c[0]) && !r.err.contains("internal error"), r.err);
			assertEquals(1, r.err.trim().split("\n").length, r.err);
			assertTrue(System.nanoTime() - t0 < 5e9, "refused up front: " + java.util.Arrays.toString(c));
			assertFalse(Files.exists(out), "nothing written for " + java.util.Arrays.toString(c));
		}
		// relative to the tile: 300 px is more than half of a 512 px tile
		final Outcome r = run("estimate", project.toString(), "--out", dir.resolve("t").toString(), "--offset-tolerance",
			"300");
		assertEquals(1, r.rc);
		assertTrue(r.err.contains("--offset-tolerance 300 px is more than half the 512 x 512 px tile"), r.err);
	}

	@Test
	void aLayerIsFoundByTheNearestZ() throws IOException {
		final Path p = variant("z.xml", xml.replace("z=\"0.0\"", "z=\"0.30000000000000004\""));
		final Outcome r = run("estimate", p.toString(), "--out", dir.resolve("z").toString(), "--layer", "0.3",
			"--threads", "2");
		assertEquals(0, r.rc, r.err);
		assertTrue(r.out.contains("z=0.30000000000000004"), r.out);
		final Outcome none = run("estimate", p.toString(), "--out", dir.resolve("z2").toString(), "--layer", "0.31");
		assertTrue(none.err.contains("no layer with z=0.31 (layers: z=0.30000000000000004)"), none.err);
		Files.delete(p);
	}

	// issue 15: more features on small, low-contrast tiles

	@SuppressWarnings("unchecked")
	private static List<Object> tilesOf(final Path out) throws IOException {
		final Map<String, Object> json = (Map<String, Object>) Json.read(out.resolve("result.json"));
		return (List<Object>) ((Map<String, Object>) json.get("input")).get("tiles");
	}

	@Test
	void upsampleAndALowerContrastThresholdFindMoreFeaturesAndAreRecorded() throws IOException {
		final Path plain = dir.resolve("plain"), up = dir.resolve("up"), low = dir.resolve("low");
		assertEquals(0, run("estimate", project.toString(), "--out", plain.toString(), "--threads", "2").rc);
		assertEquals(0, run("estimate", project.toString(), "--out", up.toString(), "--threads", "2", "--upsample")
			.rc);
		assertEquals(0, run("estimate", project.toString(), "--out", low.toString(), "--threads", "2",
			"--contrast-threshold", "0.01").rc);
		final List<Object> p = tilesOf(plain), u = tilesOf(up), l = tilesOf(low);
		for (int i = 0; i < p.size(); i++) {
			final double n = ((Number) ((Map<?, ?>) p.get(i)).get("features")).doubleValue();
			assertTrue(((Number) ((Map<?, ?>) u.get(i)).get("features")).doubleValue() > 1.5 * n, "upsample, tile " + i);
			assertTrue(((Number) ((Map<?, ?>) l.get(i)).get("features")).doubleValue() > n, "contrast, tile " + i);
		}
		final String options = new String(Files.readAllBytes(up.resolve("result.json")), StandardCharsets.UTF_8);
		assertTrue(options.contains("\"upsample\": true") && options.contains("\"contrast_threshold\": 0.04"),
			options);
	}

	// issue 26 item 5: --features mpicbg

	@Test
	void featuresMpicbgIsRefusedInOneLineWithoutMpicbg() {
		final Path out = dir.resolve("mpicbg");
		final Outcome r = run("estimate", project.toString(), "--out", out.toString(), "--features", "mpicbg");
		assertEquals(1, r.rc);
		assertTrue(r.err.contains("--features mpicbg: mpicbg is not on the classpath (it ships with Fiji"), r.err);
		assertEquals(1, r.err.trim().split("\n").length, r.err);
		assertFalse(Files.exists(out), "refused before any work");
		final Outcome bad = run("estimate", project.toString(), "--out", out.toString(), "--features", "boofcv");
		assertEquals(1, bad.rc);
		assertTrue(bad.err.contains("--features 'boofcv': expected one of overlaplens, mpicbg"), bad.err);
	}

	@Test
	void featuresMpicbgRunsMpicbgsSiftWithTheSameMatchingFitAndVerdict() throws Exception {
		final Path ours = dir.resolve("ours"), theirs = dir.resolve("theirs");
		assertEquals(0, run("estimate", project.toString(), "--out", ours.toString(), "--threads", "2").rc);
		final Outcome r = org.overlaplens.sift.MpicbgSiftTest.withMpicbg(() -> run("estimate", project.toString(),
			"--out", theirs.toString(), "--threads", "2", "--features", "mpicbg"));
		assertEquals(0, r.rc, r.err);
		final Map<?, ?> a = (Map<?, ?>) Json.read(ours.resolve("result.json")), b = (Map<?, ?>) Json.read(theirs
			.resolve("result.json"));
		assertEquals("mpicbg", ((Map<?, ?>) b.get("options")).get("features"));
		assertFalse(((Map<?, ?>) a.get("options")).containsKey("features"), "the default is not recorded (golden files)");
		assertEquals(((Map<?, ?>) a.get("verdict")).get("decision"), ((Map<?, ?>) b.get("verdict")).get("decision"));
		assertNotEquals(tilesOf(ours), tilesOf(theirs), "other features");
		final double ka = ((Number) ((Map<?, ?>) a.get("model")).get("K")).doubleValue();
		final double kb = ((Number) ((Map<?, ?>) b.get("model")).get("K")).doubleValue();
		assertEquals(ka, kb, 0.2 * Math.abs(ka), "the same lens from either SIFT");
	}

	/** The montage's project with its layer copied to z = 1 (new oids, the same images). */
	static Path twoLayers(final Path dir) throws IOException {
		final int from = xml.indexOf("<t2_layer "), to = xml.indexOf("</t2_layer>") + "</t2_layer>".length();
		final java.util.regex.Matcher m = java.util.regex.Pattern.compile("oid=\"(\\d+)\"").matcher(xml.substring(from,
			to).replace("z=\"0.0\"", "z=\"1.0\""));
		final StringBuffer copy = new StringBuffer("\n\t\t");
		while (m.find()) m.appendReplacement(copy, "oid=\"" + (Integer.parseInt(m.group(1)) + 100) + "\"");
		m.appendTail(copy);
		final Path p = montage.resolve("two-layers.xml");
		Files.write(p, (xml.substring(0, to) + copy + xml.substring(to)).getBytes(StandardCharsets.ISO_8859_1));
		return p;
	}

	@Test
	void allLayersRunsOnOneMachineAndItsConflictsAreOneLine() throws Exception {
		final Path two = twoLayers(dir);
		final Path out = dir.resolve("all");
		final Outcome r = run("estimate", two.toString(), "--out", out.toString(), "--all-layers", "--threads", "2");
		assertEquals(0, r.rc, r.err);
		assertTrue(r.out.contains("layers: 2, pooled model: " + out.resolve("result.json").toAbsolutePath()), r.out);
		assertTrue(r.out.trim().split("\n")[r.out.trim().split("\n").length - 2].startsWith("verdict: "), r.out);
		for (final String f : new String[] { "result.json", "matches.csv", "lens_by_layer.csv", "layer-0/result.json",
			"layer-1/result.json", "layer-1/corrected.xml" })
			assertTrue(Files.exists(out.resolve(f)), f);
		final Map<?, ?> pooled = (Map<?, ?>) Json.read(out.resolve("result.json"));
		assertEquals(2, ((List<?>) pooled.get("layers")).size());
		// the conflicts: one line each, exit 1, before the folder is touched
		final Path none = dir.resolve("none");
		for (final String[] extra : new String[][] { { "--layer", "1" }, { "--tiles", "0,1" }, { "--sweep-dx",
			"-2:2:1", "--sweep-dy", "-2:2:1" } }) {
			final List<String> args = new java.util.ArrayList<>(java.util.Arrays.asList("estimate", two.toString(),
				"--out", none.toString(), "--all-layers"));
			args.addAll(java.util.Arrays.asList(extra));
			final Outcome bad = run(args.toArray(new String[0]));
			assertEquals(1, bad.rc, bad.err);
			assertTrue(bad.err.startsWith("overlap-lens estimate: --all-layers "), bad.err);
			assertEquals(1, bad.err.trim().split("\n").length, bad.err);
		}
		assertFalse(Files.exists(none), "refused before any work");
		assertTrue(run("estimate", "--help").out.contains("--all-layers"), "--help names it");
	}
}
