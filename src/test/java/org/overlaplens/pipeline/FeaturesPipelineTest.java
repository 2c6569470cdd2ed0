package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;
import org.overlaplens.sift.ArrayPixelSource;
import org.overlaplens.sift.Feature;
import org.overlaplens.io.FeaturesCsv;
import org.overlaplens.sift.Region;
import org.overlaplens.sift.Sift;
import org.overlaplens.sift.SiftParameters;

import ij.ImagePlus;
import ij.io.FileSaver;
import ij.process.ShortProcessor;

class FeaturesPipelineTest {

	/** features' options for slice 1 of {@code image}. */
	static FeaturesPipeline.Options options(final Path image, final Region roi, final SiftParameters sift,
		final int threads, final Path out)
	{
		final FeaturesPipeline.Options o = new FeaturesPipeline.Options();
		o.image = image;
		o.roi = roi;
		o.sift = sift;
		o.threads = threads;
		o.out = out;
		return o;
	}

	@TempDir
	Path dir;

	@Test
	void fileFeaturesEqualArrayFeaturesAndAreWritten() {
		final int w = 180, h = 150;
		final ShortProcessor sp = new ShortProcessor(w, h);
		final SplittableRandom rnd = new SplittableRandom(8);
		for (int b = 0; b < 200; b++) {
			final int cx = rnd.nextInt(w), cy = rnd.nextInt(h), r = 2 + rnd.nextInt(6);
			sp.setValue(300 + rnd.nextInt(3000));
			sp.fillOval(cx - r, cy - r, 2 * r, 2 * r);
		}
		final Path img = dir.resolve("t.tif");
		assertTrue(new FileSaver(new ImagePlus("t", sp)).saveAsTiff(img.toString()));
		final float[] px = new float[w * h];
		double min = Double.MAX_VALUE, max = -Double.MAX_VALUE;
		for (int i = 0; i < px.length; i++) {
			px[i] = sp.get(i);
			min = Math.min(min, px[i]);
			max = Math.max(max, px[i]);
		}
		final Region roi = new Region(10, 20, 120, 100);
		final SiftParameters p = new SiftParameters();
		final List<Feature> expected = Sift.extract(new ArrayPixelSource(px, w, h, min, max), roi, p, 1);
		final Path out = dir.resolve("f.csv");
		final int n = FeaturesPipeline.run(options(img, roi, p, 2, out), Progress.NONE);
		final List<Feature> got = FeaturesCsv.read(out);
		assertTrue(n > 10, "features " + n);
		assertEquals(expected.size(), n);
		assertEquals(n, got.size());
		for (int i = 0; i < n; i++) {
			assertEquals(expected.get(i).x, got.get(i).x);
			assertEquals(expected.get(i).y, got.get(i).y);
			assertArrayEquals(expected.get(i).descriptor, got.get(i).descriptor);
		}
		final OverlapLensException e = assertThrows(OverlapLensException.class,
			() -> FeaturesPipeline.extract(img, 1, new Region(100, 0, 100, 10), p, 1));
		assertTrue(e.getMessage().startsWith(img.toString()), e.getMessage());
	}

	@Test
	void aTruncatedTiffIsRefusedAsEstimateAndUndistortRefuseIt() throws Exception {
		// the hunt: features read a cut-off TIFF (missing rows black) and wrote 1440 features, exit 0
		final ShortProcessor sp = new ShortProcessor(120, 100);
		for (int i = 0; i < 120 * 100; i++) sp.set(i, (i * 37) % 4000);
		final Path whole = dir.resolve("whole.tif"), cut = dir.resolve("cut.tif"), out = dir.resolve("cut.csv");
		assertTrue(new FileSaver(new ImagePlus("t", sp)).saveAsTiff(whole.toString()));
		final byte[] b = java.nio.file.Files.readAllBytes(whole);
		// ImageJ writes the header and IFD first, then the pixels: cutting the end leaves the IFD intact
		java.nio.file.Files.write(cut, java.util.Arrays.copyOf(b, b.length - 4000));
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> FeaturesPipeline.run(options(cut,
			null, new SiftParameters(), 1, out), Progress.NONE));
		assertTrue(e.getMessage().startsWith(cut + ": is truncated"), e.getMessage());
		assertTrue(!java.nio.file.Files.exists(out));
	}
}
