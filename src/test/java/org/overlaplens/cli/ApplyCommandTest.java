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

import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.io.Json;
import org.overlaplens.model.DivisionModel;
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
		TrakEM2ProjectCreator.write(project, "p", Arrays.asList(
			new TrakEM2ProjectCreator.NewPatch("a", "a.tif", 640, 480, 0, 0, 255, 0, 0),
			new TrakEM2ProjectCreator.NewPatch("b", "b.tif", 640, 480, 0, 0, 255, 580, 0),
			new TrakEM2ProjectCreator.NewPatch("odd", "c.tif", 320, 240, 0, 0, 255, 0, 440)));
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
		final DivisionModel truth = new DivisionModel(5e-8, 330, 250);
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
		final Map<?, ?> spec = (Map<?, ?>) parse(dir.resolve("render_transform.json"));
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
	}
}
