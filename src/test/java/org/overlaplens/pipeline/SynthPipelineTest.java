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
		assertTrue(!Files.exists(dir.resolve("project.xml")));
	}
}
