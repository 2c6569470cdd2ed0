package org.overlaplens.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;
import org.overlaplens.sift.PixelSource;

import ij.ImagePlus;
import ij.ImageStack;
import ij.io.FileSaver;
import ij.process.ShortProcessor;

class TilePixelsTest {

	private static ShortProcessor ramp(final int w, final int h, final int base) {
		final ShortProcessor ip = new ShortProcessor(w, h);
		// every row spans the same range (the strip reader samples rows for the image's own range)
		for (int i = 0; i < w * h; i++) ip.set(i, base + (i % w) * 1000 / w);
		return ip;
	}

	@Test
	void theProjectsDisplayRangeAppliesHoweverTheTileWasSaved(@TempDir final Path dir) {
		final Path tif = dir.resolve("t.tif"), zip = dir.resolve("t.zip");
		new FileSaver(new ImagePlus("t", ramp(64, 48, 100))).saveAsTiff(tif.toString());
		new FileSaver(new ImagePlus("t", ramp(64, 48, 100))).saveAsZip(zip.toString());
		for (final Path f : new Path[] { tif, zip }) {
			final PixelSource s = TilePixels.open(f, 0, 64, 48, 50, 4000);
			assertEquals(50, s.black(), f.toString());
			assertEquals(4000, s.white(), f.toString());
			final float[] row = new float[10];
			s.readRow(1, 3, 10, row, 0);
			assertEquals(100 + 3 * 1000 / 64, row[0], 0);
		}
		// no display range in the project: the image's own
		final PixelSource own = TilePixels.open(tif, 0, 64, 48, Double.NaN, Double.NaN);
		assertEquals(100, own.black());
		assertEquals(100 + 63 * 1000 / 64, own.white());
	}

	@Test
	void aStackSliceReadsThatSliceOnly(@TempDir final Path dir) {
		final ImageStack st = new ImageStack(32, 16);
		for (int k = 0; k < 3; k++) st.addSlice(ramp(32, 16, 1000 * (k + 1)));
		final Path f = dir.resolve("stack.tif");
		new FileSaver(new ImagePlus("s", st)).saveAsTiffStack(f.toString());
		final PixelSource s = TilePixels.open(f, 2, 32, 16, Double.NaN, Double.NaN);
		final float[] row = new float[1];
		s.readRow(0, 0, 1, row, 0);
		assertEquals(2000, row[0], 0, "slice 2");
	}

	@Test
	void theSizeMustBeTheProjects(@TempDir final Path dir) {
		final Path tif = dir.resolve("t.tif");
		new FileSaver(new ImagePlus("t", ramp(64, 48, 0))).saveAsTiff(tif.toString());
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> TilePixels.open(tif, 0, 64, 50,
			0, 255));
		assertTrue(e.getMessage().startsWith(tif + ": is 64 x 48 px but the project says"), e.getMessage());
	}
}
