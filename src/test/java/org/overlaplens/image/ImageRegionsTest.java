package org.overlaplens.image;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;
import org.overlaplens.sift.Feature;
import org.overlaplens.sift.PixelSource;
import org.overlaplens.sift.Region;
import org.overlaplens.sift.Sift;
import org.overlaplens.sift.SiftParameters;

import ij.ImagePlus;
import ij.ImageStack;
import ij.io.FileSaver;
import ij.process.ByteProcessor;
import ij.process.ColorProcessor;
import ij.process.FloatProcessor;
import ij.process.ShortProcessor;

class ImageRegionsTest {

	@TempDir
	Path dir;

	private static final int W = 200, H = 160;

	/** Smooth random blobs quantised to 0..255, spanning the whole 8-bit range. */
	static int[] texture(final long seed) {
		final SplittableRandom rnd = new SplittableRandom(seed);
		final double[] v = new double[W * H];
		for (int b = 0; b < 400; b++) {
			final double cx = rnd.nextDouble() * W, cy = rnd.nextDouble() * H, s = 1.5 + 3 * rnd.nextDouble();
			final double a = rnd.nextDouble() - 0.5;
			for (int y = 0; y < H; y++)
				for (int x = 0; x < W; x++)
					v[y * W + x] += a * Math.exp(-((x - cx) * (x - cx) + (y - cy) * (y - cy)) / (2 * s * s));
		}
		double min = Double.MAX_VALUE, max = -Double.MAX_VALUE;
		for (final double d : v) {
			min = Math.min(min, d);
			max = Math.max(max, d);
		}
		final int[] q = new int[v.length];
		for (int i = 0; i < v.length; i++)
			q[i] = (int) Math.round(255 * (v[i] - min) / (max - min));
		return q;
	}

	@Test
	void bitDepthsGiveTheSameFeatures() {
		final int[] t = texture(1);
		final ByteProcessor b = new ByteProcessor(W, H);
		final ShortProcessor s = new ShortProcessor(W, H);
		final FloatProcessor f = new FloatProcessor(W, H);
		for (int i = 0; i < t.length; i++) {
			b.set(i, t[i]);
			s.set(i, 1000 + 100 * t[i]);
			f.setf(i, -3 + 0.5f * t[i]);
		}
		final SiftParameters p = new SiftParameters();
		final List<Feature> fb = Sift.extract(ImageRegions.source(b, "b"), p, 1);
		final List<Feature> fs = Sift.extract(ImageRegions.source(s, "s"), p, 1);
		final List<Feature> ff = Sift.extract(ImageRegions.source(f, "f"), p, 1);
		assertTrue(fb.size() > 50, "features " + fb.size());
		// The same picture in three encodings: same features (up to float rounding of the intensities).
		assertEquals(fb.size(), fs.size(), 2);
		assertEquals(fb.size(), ff.size(), 2);
		assertTrue(sameCount(fb, fs) > 0.97 * fb.size());
		assertTrue(sameCount(fb, ff) > 0.97 * fb.size());
	}

	private static int sameCount(final List<Feature> a, final List<Feature> b) {
		int n = 0;
		for (final Feature f : a)
			for (final Feature g : b)
				if (Math.abs(f.x - g.x) < 1e-3 && Math.abs(f.y - g.y) < 1e-3 && f.distance(g) < 5) {
					n++;
					break;
				}
		return n;
	}

	@Test
	void readsRowsOfAStackSliceFromAFile() {
		final int[] t = texture(2);
		final ImageStack stack = new ImageStack(W, H);
		for (int z = 0; z < 2; z++) {
			final ShortProcessor sp = new ShortProcessor(W, H);
			for (int i = 0; i < t.length; i++)
				sp.set(i, 50 + t[i] * (z + 1));
			stack.addSlice(sp);
		}
		final Path file = dir.resolve("stack.tif");
		assertTrue(new FileSaver(new ImagePlus("s", stack)).saveAsTiffStack(file.toString()));
		final PixelSource src = ImageRegions.open(file, 2);
		assertEquals(W, src.width());
		assertEquals(H, src.height());
		assertEquals(50, src.black());
		assertEquals(50 + 2 * 255, src.white());
		final float[] row = new float[5];
		src.readRow(7, 3, 5, row, 0);
		for (int i = 0; i < 5; i++)
			assertEquals(50 + 2 * t[7 * W + 3 + i], row[i]);
		final List<Feature> inRoi = Sift.extract(src, new Region(20, 30, 100, 90), new SiftParameters(), 1);
		for (final Feature f : inRoi)
			assertTrue(f.x >= 19.5 && f.x < 119.5 && f.y >= 29.5 && f.y < 119.5);
		assertThrows(OverlapLensException.class, () -> ImageRegions.open(file, 3));
	}

	@Test
	void refusesColourAndMissingFiles() {
		final Path file = dir.resolve("rgb.tif");
		assertTrue(new FileSaver(new ImagePlus("c", new ColorProcessor(16, 16))).saveAsTiff(file.toString()));
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> ImageRegions.open(file, 1));
		assertTrue(e.getMessage().contains("colour"), e.getMessage());
		assertThrows(OverlapLensException.class, () -> ImageRegions.open(dir.resolve("none.tif"), 1));
	}
}
