package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;

import javax.xml.parsers.DocumentBuilderFactory;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.synth.MontageGeometry;
import org.overlaplens.synth.MontageSynthesizer;
import org.overlaplens.synth.Specimen;
import org.overlaplens.synth.MontageTruth;
import org.w3c.dom.Document;
import org.w3c.dom.Element;
import org.w3c.dom.NodeList;

import ij.IJ;
import ij.ImagePlus;

class SynthPipelineTest {

	static SynthPipeline.Options options(final Path dir) {
		final SynthPipeline.Options o = new SynthPipeline.Options();
		o.out = dir;
		o.tile = 256;
		o.threads = 2;
		o.seed = 42;
		return o;
	}

	@Test
	void writesTilesTruthAndAProjectThatAgree(@TempDir final Path dir) throws Exception {
		final SynthPipeline.Options o = options(dir);
		o.offsetError = 4;
		o.bitDepth = 16;
		final SynthPipeline.Result r = SynthPipeline.run(o);
		assertTrue(r.summary().contains("4 tiles of 256x256"), r.summary());
		final MontageTruth truth = org.overlaplens.io.TruthFile.read(dir.resolve("truth.json"));
		assertEquals(SynthPipeline.defaultK(256), truth.k);
		assertEquals(2e-11 * 48 * 48, truth.k, 1e-20);
		assertEquals(0.52 * 256, truth.centerX);
		assertEquals(0.48 * 256, truth.centerY);
		assertEquals(4, truth.tiles().size());
		assertEquals(16, truth.bitDepth);

		// project.xml: one patch per tile, with the truth's ids, titles, files and XML offsets
		final DocumentBuilderFactory f = DocumentBuilderFactory.newInstance();
		f.setValidating(false);
		final Document doc = f.newDocumentBuilder().parse(dir.resolve("project.xml").toFile());
		assertNotNull(doc.getDoctype(), "TrakEM2 needs a DOCTYPE");
		final NodeList patches = doc.getElementsByTagName("t2_patch");
		assertEquals(4, patches.getLength());
		boolean moved = false;
		for (int i = 0; i < 4; i++) {
			final Element p = (Element) patches.item(i);
			final MontageTruth.TileTruth t = truth.tiles().get(i);
			assertEquals(t.id, p.getAttribute("oid"));
			assertEquals(t.title, p.getAttribute("title"));
			assertEquals(t.file, p.getAttribute("file_path"));
			assertEquals("1", p.getAttribute("type"));
			final String[] m = p.getAttribute("transform").replace("matrix(", "").replace(")", "").split(",");
			assertEquals(t.xmlX, Double.parseDouble(m[4]), 1e-9);
			assertEquals(t.xmlY, Double.parseDouble(m[5]), 1e-9);
			assertTrue(Math.abs(t.xmlX - t.x) <= 4 && Math.abs(t.xmlY - t.y) <= 4);
			moved |= Math.abs(t.xmlX - t.x) > 0.1;
			final MontageGeometry.Tile g = MontageGeometry.grid(256, 2, 2, 42).tiles().get(i);
			assertEquals(g.x, t.x);
			assertEquals(g.y, t.y);
		}
		assertTrue(moved, "--offset-error must move the XML offsets");
		assertEquals(truth.tiles().get(0).x, truth.tiles().get(0).xmlX, "the first tile keeps its offset");

		// each tile file is what the renderer makes, as ImageJ reads it
		final MontageSynthesizer synth = new MontageSynthesizer(new Specimen(42), RadialDivisionModel.exact(256, 256, truth.k,
			truth.centerX, truth.centerY), 256, o.noise, 16, 1, 42);
		final MontageTruth.TileTruth t3 = truth.tiles().get(3);
		final short[] expected = synth.renderTile(MontageGeometry.grid(256, 2, 2, 42).tiles().get(3), 1);
		final ImagePlus imp = IJ.openImage(dir.resolve(t3.file).toString());
		assertEquals(ImagePlus.GRAY16, imp.getType());
		final short[] read = (short[]) imp.getProcessor().getPixels();
		assertArrayEquals(expected, read);
	}

	@Test
	void sameSeedSameBytesWhateverTheThreadCount(@TempDir final Path dir) throws Exception {
		final SynthPipeline.Options a = options(dir.resolve("a"));
		a.threads = 1;
		final SynthPipeline.Options b = options(dir.resolve("b"));
		b.threads = 2;
		SynthPipeline.run(a);
		SynthPipeline.run(b);
		for (final String name : new String[] { "tile_r0_c0.tif", "tile_r1_c1.tif", "truth.json", "project.xml" })
			assertArrayEquals(Files.readAllBytes(a.out.resolve(name)), Files.readAllBytes(b.out.resolve(name)), name);
	}

	@Test
	void refusesToOverwriteAProjectUnlessForced(@TempDir final Path dir) {
		final SynthPipeline.Options o = options(dir);
		o.tile = 64;
		SynthPipeline.run(o);
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> SynthPipeline.run(o));
		assertTrue(e.getMessage().contains("project.xml") && e.getMessage().contains("--force"), e.getMessage());
		o.force = true;
		SynthPipeline.run(o);
	}

	@Test
	void refusesToReplaceAnyExistingFileUnlessForced(@TempDir final Path dir) throws Exception {
		final SynthPipeline.Options o = options(dir);
		o.tile = 64;
		Files.createDirectories(o.out);
		final byte[] mine = { 1, 2, 3 };
		Files.write(o.out.resolve("tile_r0_c0.tif"), mine);
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> SynthPipeline.run(o));
		assertTrue(e.getMessage().contains("tile_r0_c0.tif") && e.getMessage().contains("--force"), e.getMessage());
		assertArrayEquals(mine, Files.readAllBytes(o.out.resolve("tile_r0_c0.tif")));
		assertFalse(Files.exists(o.out.resolve("truth.json")));
	}

	@Test
	void usesRealEmTextureWhenAsked(@TempDir final Path dir) {
		final Path isbi = java.nio.file.Paths.get("../shared/data/isbi2012-sstem");
		org.junit.jupiter.api.Assumptions.assumeTrue(Files.isDirectory(isbi), "../shared/data/isbi2012-sstem is absent; skipping");
		final SynthPipeline.Options plain = options(dir.resolve("plain"));
		plain.tile = 96;
		final SynthPipeline.Options textured = options(dir.resolve("textured"));
		textured.tile = 96;
		textured.texture = isbi;
		SynthPipeline.run(plain);
		final SynthPipeline.Result r = SynthPipeline.run(textured);
		assertEquals(isbi.toString(), r.truth.texture);
		assertEquals(isbi.toString(), org.overlaplens.io.TruthFile.read(r.truthFile).texture);
		final short[] a = (short[]) IJ.openImage(plain.out.resolve("tile_r0_c0.tif").toString()).getProcessor().convertToShort(false).getPixels();
		final short[] b = (short[]) IJ.openImage(textured.out.resolve("tile_r0_c0.tif").toString()).getProcessor().convertToShort(false).getPixels();
		int differ = 0;
		for (int i = 0; i < a.length; i++) if (Math.abs(a[i] - b[i]) > 8) differ++;
		assertTrue(differ > a.length / 4, "the texture must change the tiles: " + differ);
	}

	@Test
	void refusesBadOptions(@TempDir final Path dir) {
		final SynthPipeline.Options fold = options(dir);
		fold.k = 1e-4; // folds inside a 256 px tile
		assertThrows(OverlapLensException.class, () -> SynthPipeline.run(fold));
		final SynthPipeline.Options depth = options(dir);
		depth.bitDepth = 12;
		assertThrows(OverlapLensException.class, () -> SynthPipeline.run(depth));
		final SynthPipeline.Options noise = options(dir);
		noise.noise = 3;
		assertThrows(OverlapLensException.class, () -> SynthPipeline.run(noise));
		// the option at fault is the one named (the hunt: 1e9 accepted; a far --center blamed on --k)
		final SynthPipeline.Options far = options(dir);
		far.offsetError = 1e9;
		assertEquals("--offset-error must be at most half the tile (128 px), not 1000000000", assertThrows(
			OverlapLensException.class, () -> SynthPipeline.run(far)).getMessage());
		final SynthPipeline.Options centre = options(dir);
		centre.center = new double[] { 1e9, 1 };
		final OverlapLensException c = assertThrows(OverlapLensException.class, () -> SynthPipeline.run(centre));
		assertTrue(c.getMessage().startsWith("--center must lie within one tile of the 256 x 256 px tile"), c.getMessage());
		assertEquals(OverlapLensException.Kind.BAD_OPTION, c.kind());
		assertTrue(!Files.exists(dir.resolve("project.xml")));
	}

	/** A calibration file holding one degree-2 field of a 512 x 512 frame: x_u = x + 2e-4 (x^2, y^2) frame px. */
	static Path calibrationFile(final Path dir) throws Exception {
		final double[][] beta = { { 1, 0 }, { 0, 1 }, { 2e-4, 0 }, { 0, 0 }, { 0, 2e-4 }, { 0, 0 } };
		final String data = new org.overlaplens.trakem2.NonLinearTransform(2, beta, new double[6],
			new double[] { 1, 1, 1, 1, 1, 0 }, 512, 512).format();
		final Path f = dir.resolve("calibrations.json");
		Files.write(f, ("{\"id\": \"bulge\", \"className\": \"mpicbg.trakem2.transform.NonLinearCoordinateTransform\", " +
			"\"dataString\": \"" + data + "\"}").getBytes(java.nio.charset.StandardCharsets.UTF_8));
		return f;
	}

	@Test
	void rendersThroughARealCalibrationsFieldAndDescribesItInTheTruth(@TempDir final Path dir) throws Exception {
		final Path cal = calibrationFile(dir);
		final SynthPipeline.Options o = options(dir.resolve("field"));
		o.distortion = cal + "#0";
		o.columns = 3;
		o.rows = 1;
		o.overlap = 0.5;
		final SynthPipeline.Result r = SynthPipeline.run(o);
		assertTrue(r.summary().contains("calibration bulge #0"), r.summary());
		final MontageTruth t = org.overlaplens.io.TruthFile.read(r.truthFile);
		assertEquals(0, t.k);
		assertEquals(128, t.tiles().get(1).x, 0.008 * 256 + 0.05); // 50% overlap: steps of half a tile, jittered
		final java.util.Map<String, Object> d = t.distortion();
		assertEquals(cal.toString(), d.get("source"));
		assertEquals(0, ((Number) d.get("index")).intValue());
		assertEquals("bulge", d.get("id"));
		assertEquals(2.0, ((Number) d.get("scale")).doubleValue());
		// the field rebuilt from truth.json is the one rendered, and its size is what truth.json says
		final org.overlaplens.synth.CalibrationField field = SynthPipeline.field(org.overlaplens.io.LensCalibrationFile
			.select(cal.toString()).transform, 256, 256);
		final org.overlaplens.model.PointMap back = SynthPipeline.trueField(t, r.truthFile);
		final double[] a = new double[2], b = new double[2];
		for (final double[] p : org.overlaplens.model.FieldError.grid(256, 256, 9)) {
			field.apply(p[0], p[1], a);
			back.apply(p[0], p[1], b);
			assertArrayEquals(a, b, 0);
		}
		final double rms = ((Number) d.get("field_rms_px")).doubleValue();
		assertEquals(field.uncorrected().rms, rms, 1e-12);
		assertTrue(rms > 0.5 && rms < 5, "2e-4 x^2 over 512 frame px, binned 2x2, leaves about 1 px: " + rms);

		// the same montage without the field differs in its pixels; with --k it is refused
		final SynthPipeline.Options plain = options(dir.resolve("plain"));
		plain.columns = 3;
		plain.rows = 1;
		plain.overlap = 0.5;
		plain.k = 0.0;
		SynthPipeline.run(plain);
		assertFalse(java.util.Arrays.equals(Files.readAllBytes(r.tiles.get(0)), Files.readAllBytes(dir.resolve("plain")
			.resolve("tile_r0_c0.tif"))));
		final SynthPipeline.Options both = options(dir.resolve("both"));
		both.distortion = cal.toString();
		both.k = 1e-9;
		assertTrue(assertThrows(OverlapLensException.class, () -> SynthPipeline.run(both)).getMessage().startsWith(
			"--distortion and --k"));
		final SynthPipeline.Options self = options(dir);
		Files.copy(cal, dir.resolve("truth.json"));
		self.distortion = dir.resolve("truth.json").toString();
		self.force = true;
		assertTrue(assertThrows(OverlapLensException.class, () -> SynthPipeline.run(self)).getMessage().contains(
			"is an output of synth"));
		assertTrue(Files.readString(dir.resolve("truth.json")).contains("bulge"), "the input is untouched");
		final SynthPipeline.Options far = options(dir.resolve("far"));
		far.overlap = 0.95;
		assertTrue(assertThrows(OverlapLensException.class, () -> SynthPipeline.run(far)).getMessage().startsWith(
			"--overlap"));
	}

	@Test
	void makesNonSquareTilesWithTheGridScaledPerAxis(@TempDir final Path dir) throws Exception {
		final SynthPipeline.Options o = options(dir);
		o.tileHeight = 192;
		final SynthPipeline.Result r = SynthPipeline.run(o);
		final MontageTruth t = org.overlaplens.io.TruthFile.read(r.truthFile);
		assertEquals(256, t.tileWidth);
		assertEquals(192, t.tileHeight);
		assertEquals(0.48 * 192, t.centerY);
		// the report's Table 1: x offsets scaled by the width, y offsets by the height
		assertEquals(MontageGeometry.REPORT_OFFSETS[2][1] * 192 / MontageGeometry.REPORT_TILE, t.tiles().get(2).y, 1e-9);
		assertEquals(MontageGeometry.REPORT_OFFSETS[1][0] * 256 / MontageGeometry.REPORT_TILE, t.tiles().get(1).x, 1e-9);
		final ImagePlus imp = IJ.openImage(r.tiles.get(3).toString());
		assertEquals(256, imp.getWidth());
		assertEquals(192, imp.getHeight());
		assertEquals(192, org.overlaplens.trakem2.TrakEM2ProjectReader.read(r.project).patches().get(0).height, 0);
		final SynthPipeline.Options bad = options(dir.resolve("bad"));
		bad.tileHeight = 10;
		assertTrue(assertThrows(OverlapLensException.class, () -> SynthPipeline.run(bad)).getMessage().startsWith(
			"--tile-height"));
	}
}
