package org.overlaplens.testmontage;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2ProjectReader;

import ij.IJ;
import ij.ImagePlus;
import ij.process.ImageProcessor;

class MontageRendererTest {

	@TempDir
	Path dir;

	/** The renderer's own eq. (1)-(2) agrees with the project's division model (same sign and centre convention). */
	@Test
	void undistortIsTheReportsDivisionModel() {
		for (final double k : new double[] { 3e-8, -2e-8 }) {
			final RadialDivisionModel model = RadialDivisionModel.exact(512, 512, k, 300.5, 211.25);
			final double[] want = new double[2];
			for (final double[] p : new double[][] { { 0, 0 }, { 511, 7 }, { 123.4, 400.2 } }) {
				model.apply(p[0], p[1], want);
				assertArrayEquals(want, MontageRenderer.undistort(k, 300.5, 211.25, p[0], p[1]), 1e-9);
			}
		}
	}

	/**
	 * A specimen that is a known function of world position (a grating, as a world defect covering
	 * everything), no noise: tile pixel x_d must show it at offset + x_u(x_d). With the sign of K flipped
	 * the pixels would be off by a quarter of the grating's period at the corners.
	 */
	@Test
	void tilePixelShowsTheSpecimenAtOffsetPlusUndistortedPosition() throws Exception {
		final MontageRenderer.Options o = new MontageRenderer.Options();
		o.tileWidth = 320;
		o.tileHeight = 256;
		o.columns = 2;
		o.rows = 1;
		o.k = 1e-6; // about 14 px at the far corner
		o.centerX = 150;
		o.centerY = 140;
		o.noise = 0;
		o.exposure = 0;
		o.textures = EmTextures.procedural(128, 1, 1);
		final double period = 60;
		o.worldDefects.add(new MosaicSpecimen.Defect(MosaicSpecimen.DefectKind.PERIODIC, -1e4, -1e4, 2e4, 2e4, period));
		final RenderedMontage m = MontageRenderer.render(o, dir);
		final MosaicSpecimen.Defect grating = o.worldDefects.get(0);
		double worst = 0, worstFlipped = 0;
		for (int i = 0; i < 2; i++) {
			final double[] off = m.offsets.get(m.oids.get(i));
			final ImageProcessor ip = IJ.openImage(dir.resolve(String.format("img_%03d.tif", i)).toString()).getProcessor();
			for (int y = 0; y < 256; y += 17) for (int x = 0; x < 320; x += 13) {
				final double[] u = MontageRenderer.undistort(o.k, o.centerX, o.centerY, x, y);
				final double[] f = MontageRenderer.undistort(-o.k, o.centerX, o.centerY, x, y);
				final double got = ip.get(x, y) / 255.0;
				worst = Math.max(worst, Math.abs(got - grating.value(off[0] + u[0], off[1] + u[1])));
				worstFlipped = Math.max(worstFlipped, Math.abs(got - grating.value(off[0] + f[0], off[1] + f[1])));
			}
		}
		assertTrue(worst < 2.5 / 255, "largest difference from the specimen " + worst * 255 + " grey levels");
		assertTrue(worstFlipped > 40 / 255.0, "the sign of K matters: " + worstFlipped * 255);
	}

	/**
	 * Any field (issue 15's real calibrations): with {@code field} set, tile pixel x_d shows the specimen at
	 * offset + field(x_d), not at the division model's position. The field here is not radial (a quadratic
	 * shear of up to ~10 px), so a renderer that ignored it would be far off.
	 */
	@Test
	void tilePixelShowsTheSpecimenThroughAnArbitraryField() throws Exception {
		final MontageRenderer.Options o = new MontageRenderer.Options();
		o.tileWidth = 256;
		o.tileHeight = 192;
		o.columns = 2;
		o.rows = 1;
		o.noise = 0;
		o.exposure = 0;
		o.textures = EmTextures.procedural(128, 1, 1);
		o.field = (x, y, out) -> {
			out[0] = x + 1.5e-4 * y * y;
			out[1] = y - 1.0e-4 * x * x + 2;
		};
		final double period = 40;
		o.worldDefects.add(new MosaicSpecimen.Defect(MosaicSpecimen.DefectKind.PERIODIC, -1e4, -1e4, 2e4, 2e4, period));
		final RenderedMontage m = MontageRenderer.render(o, dir);
		assertTrue(Double.isNaN(m.k), "no division model behind a free field");
		final MosaicSpecimen.Defect grating = o.worldDefects.get(0);
		double worst = 0, worstIdentity = 0;
		final double[] u = new double[2];
		for (int i = 0; i < 2; i++) {
			final double[] off = m.offsets.get(m.oids.get(i));
			final ImageProcessor ip = IJ.openImage(dir.resolve(String.format("img_%03d.tif", i)).toString()).getProcessor();
			for (int y = 0; y < 192; y += 11) for (int x = 0; x < 256; x += 13) {
				o.field.apply(x, y, u);
				final double got = ip.get(x, y) / 255.0;
				worst = Math.max(worst, Math.abs(got - grating.value(off[0] + u[0], off[1] + u[1])));
				worstIdentity = Math.max(worstIdentity, Math.abs(got - grating.value(off[0] + x, off[1] + y)));
			}
		}
		assertTrue(worst < 2.5 / 255, "largest difference from the specimen " + worst * 255 + " grey levels");
		assertTrue(worstIdentity > 40 / 255.0, "the field matters: " + worstIdentity * 255);
	}

	@Test
	void writesSixteenBitTilesAndAProjectWithExactAndPerturbedOffsets() throws Exception {
		final MontageRenderer.Options o = new MontageRenderer.Options();
		o.tileWidth = 200;
		o.tileHeight = 150;
		o.columns = 3;
		o.rows = 2;
		o.bitDepth = 16;
		o.offsetError = 12.5;
		o.textures = EmTextures.procedural(128, 3, 2);
		final RenderedMontage m = MontageRenderer.render(o, dir.resolve("a"));
		final List<TrakEM2Patch> patches = TrakEM2ProjectReader.read(m.project).patches();
		assertEquals(6, patches.size());
		for (int i = 0; i < 6; i++) {
			final TrakEM2Patch p = patches.get(i);
			assertEquals(m.oids.get(i), p.oid);
			assertEquals(1, p.type);
			assertEquals(MontageRenderer.LOW16, p.min, 0);
			assertEquals(MontageRenderer.HIGH16, p.max, 0);
			final double[] t = m.offsets.get(p.oid), a = p.affine();
			assertEquals(i == 0 ? 0 : 12.5, Math.hypot(a[4] - t[0], a[5] - t[1]), 1e-9, "offset error of tile " + i);
			final ImagePlus imp = IJ.openImage(p.imagePath.toString());
			assertEquals(16, imp.getBitDepth());
			assertEquals(200, imp.getWidth());
			assertEquals(150, imp.getHeight());
			final double mean = imp.getStatistics().mean;
			assertTrue(mean > MontageRenderer.LOW16 && mean < MontageRenderer.HIGH16, "mean " + mean);
		}
		// the same options give the same bytes
		final RenderedMontage again = MontageRenderer.render(o, dir.resolve("b"));
		for (final String f : new String[] { "project.xml", "img_000.tif", "img_005.tif" })
			assertArrayEquals(Files.readAllBytes(m.folder.resolve(f)), Files.readAllBytes(again.folder.resolve(f)), f);
	}
}
