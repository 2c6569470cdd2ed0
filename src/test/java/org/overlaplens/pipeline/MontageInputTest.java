package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2Project;
import org.overlaplens.util.AtomicFiles;

class MontageInputTest {

	@TempDir
	Path dir;

	static String tile(final String id, final double z, final String url, final String transforms) {
		return "{\"tileId\": \"" + id + "\", \"z\": " + z + ", \"width\": 64, \"height\": 48, \"mipmapLevels\": {\"0\": " +
			"{\"imageUrl\": \"" + url + "\"}}, \"transforms\": " + transforms + "}";
	}

	static String translation(final double x, final double y) {
		return "{\"type\": \"list\", \"specList\": [{\"type\": \"leaf\", \"className\": " +
			"\"mpicbg.trakem2.transform.TranslationModel2D\", \"dataString\": \"" + x + " " + y + "\"}]}";
	}

	Path write(final String name, final String text) throws Exception {
		final Path p = dir.resolve(name);
		Files.write(p, text.getBytes(StandardCharsets.UTF_8));
		return p;
	}

	@Test
	void renderSpecsBecomeOneLayerPerZWithPatchesPlacedByTheirAffines() throws Exception {
		final Path f = write("s.json", "[" + tile("b", 2, "tiles/b.tif", translation(40, 0)) + ", " + tile("a", 1,
			"file:/data/a.tif", "[{\"className\": \"mpicbg.trakem2.transform.NonLinearCoordinateTransform\", " +
				"\"dataString\": \"1 2\"}, {\"className\": \"mpicbg.trakem2.transform.AffineModel2D\", \"dataString\": " +
				"\"1 0 0 1 5 6\"}]") + ", " + tile("c", 2, "c.png", translation(0, 30)) + "]");
		final MontageInput s = MontageInput.read(f);
		final TrakEM2Project p = s.project;
		assertEquals(2, p.layers().size());
		assertEquals(1.0, p.layers().get(0).z);
		assertEquals(2.0, p.layers().get(1).z);
		final TrakEM2Patch a = p.layers().get(0).patches().get(0);
		assertEquals("a", a.title);
		assertArrayEquals(new double[] { 1, 0, 0, 1, 5, 6 }, a.affine(), 0);
		assertEquals("mpicbg.trakem2.transform.NonLinearCoordinateTransform", a.transforms.get(0).className);
		assertEquals(java.nio.file.Paths.get("/data/a.tif"), a.imagePath);
		final TrakEM2Patch b = p.layers().get(1).patches().get(0), c = p.layers().get(1).patches().get(1);
		assertEquals("b", b.title);
		assertEquals("c", c.title);
		assertEquals(64, b.oWidth);
		assertEquals(48, b.oHeight);
		assertFalse(b.hasCoordinateTransform());
		assertArrayEquals(new double[] { 1, 0, 0, 1, 40, 0 }, b.affine(), 0);
		assertEquals(dir.resolve("tiles").resolve("b.tif").toAbsolutePath(), b.imagePath);
		assertEquals("b", s.tileOf(b).tileId);
		// a TrakEM2 project is read as before
		assertTrue(MontageInput.read(writeProject()).render == null);
	}

	Path writeProject() {
		final Path xml = dir.resolve("p.xml");
		AtomicFiles.write(xml, org.overlaplens.trakem2.TrakEM2ProjectCreator.encode("p", java.util.Collections.singletonList(
			new org.overlaplens.trakem2.TrakEM2ProjectCreator.NewPatch("t", "t.tif", 64, 48, 0, 0, 255, 0, 0))));
		return xml;
	}

	static EstimateOptions estimate(final Path specs, final Path out) {
		final EstimateOptions o = new EstimateOptions();
		o.project = specs;
		o.outDir = out;
		// the specs' tiles are 64 x 48 px: tolerance and windows within half a tile (EstimateOptions.validateAgainst)
		o.offsetTolerance = 10;
		o.analysisWindow = 20;
		return o;
	}

	@Test
	void badSpecsStopEstimateWithOneLineNamingTheFile() throws Exception {
		final String[][] cases = {
			{ "[" + tile("a", 0, "http://renderer/render-ws/a.jpg", translation(0, 0)) + "]", "tile a: image URL scheme 'http:' is not supported" },
			{ "[" + tile("a", 0, "a.tif", translation(0, 0)) + ", {\"tileId\": ", "is not valid JSON: line 1" },
			{ "{\"tileIdToSpecMap\": {\"a\": " + tile("a", 0, "a.tif", "{\"type\": \"list\", \"specList\": [{\"type\": " +
				"\"ref\", \"refId\": \"lens\"}]}") + "}}", "tile a: references transform \"lens\", which the file does not define" },
			{ "[" + tile("a", 0, "missing-a.tif", translation(0, 0)) + ", " + tile("b", 0, "missing-b.tif", translation(40, 0)) +
				"]", "missing-a.tif" },
			{ "[" + tile("a", 0, "a.tif", "[{\"className\": \"mpicbg.trakem2.transform.NonLinearCoordinateTransform\", " +
				"\"dataString\": \"1 2\"}]") + ", " + tile("b", 0, "b.tif", translation(40, 0)) + "]", "already has a coordinate transform" } };
		int i = 0;
		for (final String[] c : cases) {
			final Path f = write("bad" + i + ".json", c[0]);
			final Path out = dir.resolve("out" + i++);
			final OverlapLensException e = assertThrows(OverlapLensException.class, () -> new EstimatePipeline(estimate(f,
				out), Progress.NONE).run());
			assertTrue(e.getMessage().contains(c[1]) && !e.getMessage().contains("\n"), e.getMessage());
			assertTrue(e.getMessage().contains(f.getFileName().toString()) || e.getMessage().contains("missing-a.tif"),
				e.getMessage());
			assertFalse(Files.exists(out.resolve("result.json")));
		}
	}
}
