package org.overlaplens.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.stream.Stream;

import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.util.AtomicFiles;
import org.overlaplens.util.Json;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.trakem2.CoordinateTransforms;
import org.overlaplens.trakem2.NonLinearTransform;
import org.overlaplens.trakem2.NonLinearTransformFit;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2Project;
import org.overlaplens.trakem2.TrakEM2ProjectCreator;
import org.overlaplens.trakem2.TrakEM2ProjectReader;

class ApplyCommandTest {

	@TempDir
	Path dir;
	Path project, result;
	final StringWriter out = new StringWriter(), err = new StringWriter();

	@BeforeEach
	void setUp() throws Exception {
		project = dir.resolve("project.xml");
		AtomicFiles.write(project, TrakEM2ProjectCreator.encode("p", Arrays.asList(
			new TrakEM2ProjectCreator.NewPatch("a", "a.tif", 640, 480, 0, 0, 255, 0, 0),
			new TrakEM2ProjectCreator.NewPatch("b", "b.tif", 640, 480, 0, 0, 255, 580, 0),
			new TrakEM2ProjectCreator.NewPatch("odd", "c.tif", 320, 240, 0, 0, 255, 0, 440))));
		result = dir.resolve("result.json");
		final Map<String, Object> model = new LinkedHashMap<>();
		model.put("type", "division");
		model.put("K", 5e-8);
		model.put("center", Arrays.asList(330.0, 250.0));
		model.put("tile_size", Arrays.asList(640.0, 480.0));
		final Map<String, Object> root = new LinkedHashMap<>();
		root.put("model", model);
		Files.write(result, Json.write(root).getBytes(StandardCharsets.UTF_8));
	}

	private int run(final String... args) {
		return Main.run(args, new PrintWriter(out, true), new PrintWriter(err, true));
	}

	@Test
	void correctsTheTilesOfTheModelsSizeAndWarnsAboutTheOthers() {
		final Path corrected = dir.resolve("corrected.xml");
		assertEquals(0, run("apply", project.toString(), "--model", result.toString(), "--out", corrected.toString()), err.toString());
		final String o = out.toString();
		assertTrue(o.contains("max error"), o);
		assertTrue(o.contains("warning: patch 7 (odd) is 320 x 240 px"), o);
		assertTrue(o.contains("corrected 2 of 3 patches"), o);
		final TrakEM2Project p = TrakEM2ProjectReader.read(corrected);
		// written without its least-squares affine over the tile (issue 25)
		final org.overlaplens.model.PointMap truth = org.overlaplens.model.AffineFreeCorrection.of(RadialDivisionModel
			.exact(640, 480, 5e-8, 330, 250), 640, 480);
		for (final TrakEM2Patch patch : p.patches()) {
			if (patch.title.equals("odd")) {
				assertTrue(patch.transforms.isEmpty());
				continue;
			}
			assertEquals(NonLinearTransform.CLASS_NAME, patch.transforms.get(0).className);
			final double e = NonLinearTransformFit.error(CoordinateTransforms.toPointMap(patch.transforms.get(0)), truth, 640, 480)[0];
			assertTrue(e < 0.01, "fit error " + e);
		}
		// render's form of the same correction beside it: the data string of the corrected patches
		final Map<?, ?> spec = (Map<?, ?>) parse(dir.resolve("corrected.render_transform.json"));
		assertEquals("mpicbg.trakem2.transform.NonLinearCoordinateTransform", spec.get("className"));
		assertEquals(p.patches().get(0).transforms.get(0).data, spec.get("dataString"));
		assertEquals(Arrays.asList("lens"), ((Map<?, ?>) spec.get("metaData")).get("labels"));
	}

	private static Object parse(final Path json) {
		try {
			return Json.parse(new String(Files.readAllBytes(json), StandardCharsets.UTF_8));
		}
		catch (final Exception e) {
			throw new AssertionError(json + ": " + e);
		}
	}

	@Test
	void forceSizeCorrectsAllAndDegreeIsUsed() {
		final Path corrected = dir.resolve("c.xml.gz");
		assertEquals(0, run("apply", project.toString(), "--model", result.toString(), "--out", corrected.toString(),
			"--force-size", "--degree", "3"), err.toString());
		assertTrue(out.toString().contains("corrected anyway"), out.toString());
		final TrakEM2Project p = TrakEM2ProjectReader.read(corrected);
		for (final TrakEM2Patch patch : p.patches()) assertTrue(patch.transforms.get(0).data.startsWith("3 10 "));
	}

	@Test
	void refusesTheInputAsOutputAndLeavesItAlone() throws Exception {
		final byte[] before = Files.readAllBytes(project);
		assertEquals(1, run("apply", project.toString(), "--model", result.toString(), "--out", project.toString()));
		assertTrue(err.toString().contains("is the input project"), err.toString());
		assertEquals(1, err.toString().trim().split("\n").length);
		assertArrayEquals(before, Files.readAllBytes(project));
	}

	private void assertFailsWith(final String resultText, final String expected) throws Exception {
		Files.write(result, resultText.getBytes(StandardCharsets.UTF_8));
		final Path o = dir.resolve("o.xml");
		assertEquals(1, run("apply", project.toString(), "--model", result.toString(), "--out", o.toString()));
		final String e = err.toString();
		assertTrue(e.contains(result.toString()) && e.contains(expected), e);
		assertEquals(1, e.trim().split("\n").length, e);
		assertFalse(e.contains("Exception"), e);
		assertFalse(Files.exists(o));
		err.getBuffer().setLength(0);
	}

	@Test
	void oneLineErrorsForMissingOrGarbledResults() throws Exception {
		assertFailsWith("{\"model\": {\"type\": \"division\", \"K\": 1e-8", "not valid JSON");
		assertFailsWith("{\"offsets\": {}}", "no \"model\" object");
		assertFailsWith("{\"model\": {\"type\": \"division\", \"K\": 1e-8, \"center\": [1, 2]}}", "tile_size");
		assertFailsWith("{\"model\": {\"type\": \"wobbly\"}}", "not known");
		assertFailsWith("{\"model\": {\"type\": \"division\", \"K\": 1e-4, \"center\": [320, 240], \"tile_size\": [640, 480]}}", "folds");
		Files.delete(result);
		assertEquals(1, run("apply", project.toString(), "--model", result.toString(), "--out", dir.resolve("o.xml").toString()));
		assertTrue(err.toString().contains("no such file"), err.toString());
	}

	@Test
	void helpWorks() {
		assertEquals(0, run("apply", "--help"));
		assertTrue(out.toString().contains("--force-size") && out.toString().contains("--degree"), out.toString());
		for (final String o : new String[] { "--force ", "--replace", "--append", "--keep-positions" })
			assertTrue(out.toString().contains(o), o);
	}

	// issue 13: outputs never replace an input or a file the tool did not make

	private String apply(final String... extra) {
		out.getBuffer().setLength(0);
		err.getBuffer().setLength(0);
		final String[] base = { "apply", project.toString(), "--model", result.toString() };
		final String[] args = Arrays.copyOf(base, base.length + extra.length);
		System.arraycopy(extra, 0, args, base.length, extra.length);
		return run(args) + "|" + err;
	}

	@Test
	void refusesATileImageAsOutputInAnySpellingEvenWithForce() throws Exception {
		final byte[] tem = { 0x49, 0x49, 42, 0, 1, 2, 3 };
		Files.write(dir.resolve("a.tif"), tem);
		Files.write(dir.resolve("b.tif"), tem);
		final String spelled = dir.resolve("../" + dir.getFileName() + "/./b.tif").toString();
		for (final String o : new String[] { dir.resolve("a.tif").toString(), spelled }) {
			for (final String[] extra : new String[][] { { "--out", o }, { "--out", o, "--force" } }) {
				final String r = apply(extra);
				assertTrue(r.startsWith("1|") && r.contains("image of patch"), r);
			}
		}
		final Path link = dir.resolve("link.tif");
		Files.createSymbolicLink(link, dir.resolve("a.tif"));
		assertTrue(apply("--out", link.toString(), "--force").startsWith("1|"));
		assertArrayEquals(tem, Files.readAllBytes(dir.resolve("a.tif")));
		assertArrayEquals(tem, Files.readAllBytes(dir.resolve("b.tif")));
		// the model file and the project: refused with --force too
		final byte[] model = Files.readAllBytes(result);
		assertTrue(apply("--out", result.toString(), "--force").contains("--model file"));
		assertArrayEquals(model, Files.readAllBytes(result));
		assertTrue(apply("--out", project.toString(), "--force").contains("is the input project"));
	}

	@Test
	void anExistingOutputNeedsForce() throws Exception {
		final Path o = dir.resolve("mine.xml");
		Files.write(o, "my notes".getBytes(StandardCharsets.UTF_8));
		final String r = apply("--out", o.toString());
		assertTrue(r.startsWith("1|") && r.contains("exists already") && r.contains("--force"), r);
		assertEquals("my notes", new String(Files.readAllBytes(o), StandardCharsets.UTF_8));
		assertTrue(apply("--out", o.toString(), "--force").startsWith("0|"));
		assertEquals(2, TrakEM2ProjectReader.read(o).patches().stream().filter(x -> !x.transforms.isEmpty()).count());
	}

	@Test
	void aCorrectedProjectIsRefusedUnlessReplaceOrAppend() throws Exception {
		final Path once = dir.resolve("once.xml");
		assertTrue(apply("--out", once.toString()).startsWith("0|"));
		project = once;
		final Path twice = dir.resolve("twice.xml");
		String r = apply("--out", twice.toString());
		assertTrue(r.startsWith("1|") && r.contains("already has a lens correction") && r.contains("--replace"), r);
		assertFalse(Files.exists(twice));
		assertTrue(apply("--out", twice.toString(), "--replace", "--append").startsWith("1|"));
		assertTrue(Files.exists(dir.resolve("once.render_transform.json")), "each corrected project has its own spec");
		assertFalse(Files.exists(dir.resolve("twice.render_transform.json")), "a refused run writes none");

		// --replace: one lens correction per patch, the same box and transform as a single apply
		assertTrue(apply("--out", twice.toString(), "--replace").startsWith("0|"), err.toString());
		final TrakEM2Project a = TrakEM2ProjectReader.read(once), b = TrakEM2ProjectReader.read(twice);
		for (final TrakEM2Patch pa : a.patches()) {
			final TrakEM2Patch pb = b.patch(pa.oid);
			assertEquals(pa.transforms.size(), pb.transforms.size());
			if (pa.transforms.isEmpty()) continue;
			assertFalse(pb.transforms.get(0).isList(), pb.transforms.toString());
			assertEquals(pa.transforms.get(0).data, pb.transforms.get(0).data);
			assertArrayEquals(pa.affine(), pb.affine(), 1e-9);
			assertEquals(pa.width, pb.width, 1e-9);
		}
		// --append: the second one after the first, as asked
		final Path appended = dir.resolve("appended.xml");
		assertTrue(apply("--out", appended.toString(), "--append").startsWith("0|"));
		final TrakEM2Patch pc = TrakEM2ProjectReader.read(appended).patches().get(0);
		assertEquals(2, pc.transforms.get(0).children.size());
	}

	@Test
	void theNewMipmapsFolderExistsBesideTheCorrectedProjectOnlyWhenItIsWritten() throws Exception {
		final Path sub = dir.resolve("sub");
		Files.createDirectories(sub);
		final Path o = sub.resolve("c.xml");
		assertTrue(apply("--out", o.toString()).startsWith("0|"));
		final String text = new String(Files.readAllBytes(o), StandardCharsets.ISO_8859_1);
		final java.util.regex.Matcher m = java.util.regex.Pattern.compile("mipmaps_folder=\"([^\"]+)\"").matcher(text);
		assertTrue(m.find());
		final Path mipmaps = sub.resolve(m.group(1));
		assertTrue(Files.isDirectory(mipmaps), mipmaps.toString());
		try (Stream<Path> s = Files.list(mipmaps)) {
			assertEquals(0, s.count());
		}
		// a refused run makes none
		final Path other = dir.resolve("other");
		Files.createDirectories(other);
		Files.write(result, "{\"model\": {\"type\": \"brown\", \"k1\": 50, \"k2\": 0, \"p1\": 0, \"p2\": 0, \"tile_size\": [640, 480]}}"
			.getBytes(StandardCharsets.UTF_8));
		assertTrue(apply("--out", other.resolve("c.xml").toString()).startsWith("1|"));
		try (Stream<Path> s = Files.list(other)) {
			assertEquals(0, s.count());
		}
	}

	@Test
	void everyFamilyGetsTheFoldCheck() throws Exception {
		assertFailsWith("{\"model\": {\"type\": \"brown\", \"k1\": 50, \"k2\": 0, \"p1\": 0, \"p2\": 0, " +
			"\"tile_size\": [640, 480]}}", "no lens distortion");
		assertFailsWith("{\"model\": {\"type\": \"brown\", \"k1\": -3, \"k2\": 0, \"p1\": 0, \"p2\": 0, " +
			"\"tile_size\": [640, 480]}}", "folds");
		assertFailsWith("{\"model\": {\"type\": \"division2\", \"K1\": 1e-5, \"K2\": 0, \"center\": [320, 240], " +
			"\"tile_size\": [640, 480]}}", "folds");
	}

	@Test
	void aResultJsonWithAByteOrderMarkIsRead() throws Exception {
		final byte[] body = Files.readAllBytes(result);
		final byte[] bom = new byte[body.length + 3];
		bom[0] = (byte) 0xEF;
		bom[1] = (byte) 0xBB;
		bom[2] = (byte) 0xBF;
		System.arraycopy(body, 0, bom, 3, body.length);
		Files.write(result, bom);
		assertTrue(apply("--out", dir.resolve("c.xml").toString()).startsWith("0|"), err.toString());
	}

	@Test
	void forceSizeReportsTheErrorOverThePatchesItIsAppliedTo() throws Exception {
		AtomicFiles.write(project, TrakEM2ProjectCreator.encode("p", Arrays.asList(
			new TrakEM2ProjectCreator.NewPatch("a", "a.tif", 640, 480, 0, 0, 255, 0, 0),
			new TrakEM2ProjectCreator.NewPatch("big", "big.tif", 1920, 1440, 0, 0, 255, 700, 0))));
		assertTrue(apply("--out", dir.resolve("c.xml").toString(), "--force-size").startsWith("0|"), err.toString());
		final String o = out.toString();
		final java.util.regex.Matcher m = java.util.regex.Pattern.compile("over the 1920 x 1440 px patches corrected " +
			"with --force-size: max error ([0-9.e+-]+) px").matcher(o);
		assertTrue(m.find(), o);
		final double e = Double.parseDouble(m.group(1));
		// the polynomial extrapolates there: far worse than over the model's own tile, and said so
		assertTrue(e > 0.1, o);
		assertTrue(o.contains("warning: on the 1920 x 1440 px patches the fit is off"), o);
		assertTrue(o.contains("over the model's 640 x 480 px tile"), o);
	}

	@Test
	void charactersOutsideTheProjectsEncodingBecomeCharacterReferences() throws Exception {
		final String text = new String(Files.readAllBytes(project), StandardCharsets.ISO_8859_1);
		Files.write(project, text.replace("a.tif", "&#28450;.tif").getBytes(StandardCharsets.ISO_8859_1));
		final Path sub = dir.resolve("sub");
		Files.createDirectories(sub);
		final Path o = sub.resolve("c.xml");
		assertTrue(apply("--out", o.toString()).startsWith("0|"), err.toString());
		final String written = new String(Files.readAllBytes(o), StandardCharsets.ISO_8859_1);
		assertTrue(written.contains("../&#28450;.tif"), written);
		assertFalse(written.contains("?.tif"), written);
		assertEquals(dir.resolve("\u6f22.tif").toAbsolutePath().normalize(), TrakEM2ProjectReader.read(o).patches().get(0)
			.imagePath.toAbsolutePath().normalize());
	}
}
