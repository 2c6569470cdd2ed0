package org.overlaplens.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import ij.ImagePlus;
import ij.io.FileSaver;
import ij.process.ByteProcessor;
import ij.process.FloatProcessor;
import ij.process.ImageProcessor;
import ij.process.ShortProcessor;

class TiffStripReaderTest {

	@Test
	void readsImageJTiffsOfEveryDepthExactly(@TempDir final Path dir) {
		final SplittableRandom rnd = new SplittableRandom(3);
		final int w = 97, h = 61;
		for (final ImageProcessor ip : new ImageProcessor[] { new ByteProcessor(w, h), new ShortProcessor(w, h),
			new FloatProcessor(w, h) })
		{
			for (int i = 0; i < w * h; i++) ip.setf(i, (float) (ip instanceof FloatProcessor ? rnd.nextDouble(-3, 3) : rnd
				.nextInt(ip instanceof ByteProcessor ? 256 : 65536)));
			final Path f = dir.resolve(ip.getBitDepth() + ".tif");
			new FileSaver(new ImagePlus("t", ip)).saveAsTiff(f.toString());
			try (TiffStripReader r = TiffStripReader.open(f)) {
				assertNotNull(r, "ImageJ's " + ip.getBitDepth() + "-bit TIFF is strip-readable");
				assertEquals(w, r.width);
				assertEquals(h, r.height);
				final int x = 13, y = 7, rw = 40, rh = 30;
				final float[] got = new float[rw * rh];
				r.read(x, y, rw, rh, got);
				final float[] want = new float[rw * rh];
				for (int j = 0; j < rh; j++) for (int i = 0; i < rw; i++) want[j * rw + i] = ip.getf(x + i, y + j);
				assertArrayEquals(want, got, ip.getBitDepth() + "-bit region");
			}
		}
	}

	@Test
	void declinesWhatItCannotRead(@TempDir final Path dir) throws Exception {
		final Path png = dir.resolve("x.png");
		new FileSaver(new ImagePlus("t", new ByteProcessor(8, 8))).saveAsPng(png.toString());
		assertNull(TiffStripReader.open(png));
		final Path junk = dir.resolve("junk.tif");
		Files.write(junk, new byte[] { 'I', 'I', 42, 0, (byte) 0xff, 0x7f, 0, 0 });
		assertNull(TiffStripReader.open(junk));
		assertNull(TiffStripReader.open(dir.resolve("missing.tif")));
	}
}
