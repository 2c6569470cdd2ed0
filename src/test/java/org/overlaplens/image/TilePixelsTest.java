package org.overlaplens.image;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;
import org.overlaplens.sift.Feature;
import org.overlaplens.sift.PixelSource;
import org.overlaplens.sift.Sift;
import org.overlaplens.sift.SiftParameters;

import ij.ImagePlus;
import ij.ImageStack;
import ij.io.FileSaver;
import ij.process.FloatProcessor;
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

	/** Smooth blobs, with a NaN hole, a +Inf and a -Inf pixel; every row holds the finite minimum and maximum. */
	private static FloatProcessor floatTileWithHoles(final int w, final int h) {
		final FloatProcessor ip = new FloatProcessor(w, h);
		for (int y = 0; y < h; y++) for (int x = 0; x < w; x++)
			ip.setf(x, y, (float) (1000 + 300 * Math.sin(x * 0.21) * Math.cos(y * 0.17) + 200 * Math.sin((x + 2 * y) *
				0.05)));
		for (int y = 0; y < h; y++) {
			ip.setf(0, y, 400);
			ip.setf(1, y, 1600);
		}
		for (int y = 40; y < 70; y++) for (int x = 50; x < 90; x++) ip.setf(x, y, Float.NaN);
		ip.setf(100, 20, Float.POSITIVE_INFINITY);
		ip.setf(20, 100, Float.NEGATIVE_INFINITY);
		return ip;
	}

	@Test
	void nanAndInfinityReadTheSameFromStripsAsThroughImageJ(@TempDir final Path dir) {
		// issue 13: the strip reader passed NaN into SIFT (112 matches where ImageJ's path gave 605)
		final int w = 160, h = 128;
		final Path tif = dir.resolve("f.tif"), zip = dir.resolve("f.zip");
		new FileSaver(new ImagePlus("f", floatTileWithHoles(w, h))).saveAsTiff(tif.toString());
		new FileSaver(new ImagePlus("f", floatTileWithHoles(w, h))).saveAsZip(zip.toString());
		for (final double[] range : new double[][] { { Double.NaN, Double.NaN }, { 500, 1500 } }) {
			final PixelSource strips = TilePixels.open(tif, 0, w, h, range[0], range[1]);
			final PixelSource imagej = TilePixels.open(zip, 0, w, h, range[0], range[1]);
			assertEquals(imagej.black(), strips.black(), "black");
			assertEquals(imagej.white(), strips.white(), "white");
			final float[] a = new float[w], b = new float[w];
			for (int y = 0; y < h; y++) {
				strips.readRow(y, 0, w, a, 0);
				imagej.readRow(y, 0, w, b, 0);
				org.junit.jupiter.api.Assertions.assertArrayEquals(b, a, "row " + y);
				for (final float v : a) assertTrue(Float.isFinite(v), "row " + y + " has " + v);
			}
			final float[] hole = new float[1];
			strips.readRow(50, 60, 1, hole, 0);
			assertEquals((float) strips.black(), hole[0], "a masked pixel reads as black");
			final List<Feature> fs = Sift.extract(strips, new SiftParameters(), 1);
			final List<Feature> fi = Sift.extract(imagej, new SiftParameters(), 1);
			assertTrue(fs.size() > 10, fs.size() + " features");
			assertEquals(fi.size(), fs.size(), "features");
			for (int k = 0; k < fs.size(); k++) {
				assertEquals(fi.get(k).x, fs.get(k).x, 0, "x of feature " + k);
				assertEquals(fi.get(k).y, fs.get(k).y, 0, "y of feature " + k);
				org.junit.jupiter.api.Assertions.assertArrayEquals(fi.get(k).descriptor, fs.get(k).descriptor);
			}
		}
	}
}
