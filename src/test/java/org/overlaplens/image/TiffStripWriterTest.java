package org.overlaplens.image;

import org.overlaplens.util.AtomicFiles;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.ByteArrayOutputStream;
import java.nio.file.Path;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import ij.IJ;
import ij.ImagePlus;
import ij.io.Opener;

class TiffStripWriterTest {

	@Test
	void imageJReadsTheSamePixels(@TempDir final Path dir) {
		final SplittableRandom random = new SplittableRandom(3);
		for (final int bits : new int[] { 8, 16 }) for (final int rowsPerStrip : new int[] { 16, 1000 }) {
			final int w = 37, h = 53;
			final short[] img = new short[w * h];
			for (int i = 0; i < img.length; i++) img[i] = (short) random.nextInt(bits == 8 ? 256 : 65536);
			// extreme values too
			img[0] = 0;
			img[1] = (short) (bits == 8 ? 255 : 65535);
			final Path file = dir.resolve("t" + bits + "_" + rowsPerStrip + ".tif");
			AtomicFiles.write(file, out -> {
				final TiffStripWriter tw = new TiffStripWriter(out, w, h, bits, rowsPerStrip);
				for (int y0 = 0; y0 < h; y0 += rowsPerStrip) {
					final int n = Math.min(rowsPerStrip, h - y0);
					final short[] strip = new short[n * w];
					System.arraycopy(img, y0 * w, strip, 0, strip.length);
					tw.strip(y0, n, strip);
				}
				tw.finish();
			});
			for (final ImagePlus imp : new ImagePlus[] { new Opener().openImage(file.toString()), IJ.openImage(file.toString()) }) {
				assertNotNull(imp, "ImageJ cannot open " + file);
				assertEquals(bits == 8 ? ImagePlus.GRAY8 : ImagePlus.GRAY16, imp.getType());
				assertEquals(w, imp.getWidth());
				assertEquals(h, imp.getHeight());
				assertEquals(1, imp.getStackSize());
				for (int y = 0; y < h; y++) for (int x = 0; x < w; x++)
					assertEquals(img[y * w + x] & 0xFFFF, imp.getProcessor().get(x, y), "pixel " + x + "," + y + " of " + file);
			}
		}
	}

	@Test
	void refusesStripsOutOfOrderOrMissing() throws Exception {
		final TiffStripWriter tw = new TiffStripWriter(new ByteArrayOutputStream(), 4, 4, 8, 2);
		assertThrows(IllegalArgumentException.class, () -> tw.strip(2, 2, new short[8]));
		tw.strip(0, 2, new short[8]);
		assertThrows(IllegalStateException.class, tw::finish);
		assertThrows(IllegalArgumentException.class, () -> new TiffStripWriter(new ByteArrayOutputStream(), 4, 4, 12, 2));
	}
}
