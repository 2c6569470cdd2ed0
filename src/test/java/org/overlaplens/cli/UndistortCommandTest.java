package org.overlaplens.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class UndistortCommandTest {

	@TempDir
	Path dir;
	final StringWriter out = new StringWriter(), err = new StringWriter();

	private int run(final String... args) {
		return Main.run(args, new PrintWriter(out, true), new PrintWriter(err, true));
	}

	@Test
	void helpNamesTheOptions() {
		assertEquals(0, run("undistort", "--help"));
		for (final String o : new String[] { "PROJECT-or-SPECS", "--model", "--out", "--interpolation" })
			assertTrue(out.toString().contains(o), out.toString());
		assertEquals(0, run("--help"));
		assertTrue(out.toString().contains("undistort"), out.toString());
	}

	@Test
	void badInputIsOneLine() throws Exception {
		final Path specs = dir.resolve("s.json"), model = dir.resolve("result.json");
		Files.write(specs, "[{\"tileId\": \"a\", \"width\": 64, \"height\": 64, \"mipmapLevels\": {\"0\": {\"imageUrl\": \"a.tif\"}}}]"
			.getBytes(StandardCharsets.UTF_8));
		writeModel(model);
		assertEquals(1, run("undistort", specs.toString(), "--model", model.toString(), "--out", dir.resolve("o")
			.toString(), "--interpolation", "nearest"));
		assertTrue(err.toString().contains("--interpolation must be bilinear or bicubic"), err.toString());
		err.getBuffer().setLength(0);
		assertEquals(1, run("undistort", specs.toString(), "--model", model.toString(), "--out", dir.resolve("o").toString()));
		assertTrue(err.toString().contains("a.tif: no such image file"), err.toString());
		assertEquals(1, err.toString().trim().split("\n").length, err.toString());
		err.getBuffer().setLength(0);
		// a word in any case: past the option, to the missing tile
		assertEquals(1, run("undistort", specs.toString(), "--model", model.toString(), "--out", dir.resolve("o")
			.toString(), "--interpolation", "BiLinear"));
		assertTrue(err.toString().contains("a.tif: no such image file"), err.toString());
		assertFalse(Files.exists(dir.resolve("o").resolve("s.json")), "no specs pointing at missing tiles");
	}

	@Test
	void aMissingTileIsFoundBeforeAnyCorrectedTileIsWritten() throws Exception {
		writeTileA();
		final Path specs = dir.resolve("s.json"), model = dir.resolve("result.json"), o = dir.resolve("o");
		Files.write(specs, ("[{\"tileId\": \"a\", \"width\": 64, \"height\": 64, \"mipmapLevels\": {\"0\": " +
			"{\"imageUrl\": \"a.tif\"}}}, {\"tileId\": \"b\", \"width\": 64, \"height\": 64, \"mipmapLevels\": " +
			"{\"0\": {\"imageUrl\": \"b.tif\"}}}]").getBytes(StandardCharsets.UTF_8));
		writeModel(model);
		assertEquals(1, run("undistort", specs.toString(), "--model", model.toString(), "--out", o.toString()));
		assertTrue(err.toString().contains("b.tif: no such image file"), err.toString());
		assertEquals(1, err.toString().trim().split("\n").length, err.toString());
		assertFalse(Files.exists(o.resolve("a.tif")), "no corrected tile from a run that fails on its input");
	}

	@Test
	void existingOutputsAreReplacedOnlyWithForce() throws Exception {
		writeTileA();
		final Path specs = dir.resolve("s.json"), model = dir.resolve("result.json"), o = dir.resolve("o");
		Files.write(specs, ("[{\"tileId\": \"a\", \"width\": 64, \"height\": 64, \"mipmapLevels\": {\"0\": " +
			"{\"imageUrl\": \"a.tif\"}}}]").getBytes(StandardCharsets.UTF_8));
		writeModel(model);
		Files.createDirectories(o);
		Files.write(o.resolve("a.tif"), "the user's own file".getBytes(StandardCharsets.UTF_8));
		assertEquals(1, run("undistort", specs.toString(), "--model", model.toString(), "--out", o.toString()));
		assertTrue(err.toString().contains("a.tif: exists already") && err.toString().contains("--force"), err.toString());
		assertEquals("the user's own file", new String(Files.readAllBytes(o.resolve("a.tif")), StandardCharsets.UTF_8));
		assertFalse(Files.exists(o.resolve("s.json")), "a refused run writes nothing");
		assertEquals(0, run("undistort", specs.toString(), "--model", model.toString(), "--out", o.toString(), "--force"),
			err.toString());
		assertTrue(Files.exists(o.resolve("s.json")));
		assertFalse(new String(Files.readAllBytes(o.resolve("a.tif")), StandardCharsets.ISO_8859_1).startsWith("the user"));
	}

	/** A 64 x 64 8-bit tile a.tif in the test folder. */
	private void writeTileA() {
		final ij.process.ByteProcessor bp = new ij.process.ByteProcessor(64, 64);
		for (int i = 0; i < 64 * 64; i++) bp.set(i, i % 251);
		new ij.io.FileSaver(new ij.ImagePlus("a", bp)).saveAsTiff(dir.resolve("a.tif").toString());
	}

	/** A division model for 64 x 64 px tiles. */
	private static void writeModel(final Path model) throws java.io.IOException {
		Files.write(model, ("{\"model\": {\"type\": \"division\", \"K\": 1e-6, \"center\": [32, 32], \"tile_size\": " +
			"[64, 64]}}").getBytes(StandardCharsets.UTF_8));
	}
}
