package org.overlaplens.image;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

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

	/** A 16-bit TIFF from TiffStripWriter, pixel (x, y) = 1000 y + x. */
	private static byte[] written(final int w, final int h, final int rowsPerStrip) throws Exception {
		final java.io.ByteArrayOutputStream out = new java.io.ByteArrayOutputStream();
		final TiffStripWriter tw = new TiffStripWriter(out, w, h, 16, rowsPerStrip);
		final int rps = Math.min(rowsPerStrip, h);
		for (int y0 = 0; y0 < h; y0 += rps) {
			final int rows = Math.min(rps, h - y0);
			final short[] px = new short[rows * w];
			for (int r = 0; r < rows; r++) for (int x = 0; x < w; x++) px[r * w + x] = (short) (1000 * (y0 + r) + x);
			tw.strip(y0, rows, px);
		}
		tw.finish();
		return out.toByteArray();
	}

	/** Byte 114: the value of the RowsPerStrip entry (the 9th of TiffStripWriter's IFD at byte 8). */
	private static final int ROWS_PER_STRIP_VALUE = 8 + 2 + 12 * 8 + 8;

	@Test
	void theLastRowAndStripBoundariesReadTheirStrip(@TempDir final Path dir) throws Exception {
		final int w = 37, h = 61;
		// rows per strip dividing the height or not, one row per strip, the last strip a single row, one strip
		for (final int rps : new int[] { 8, 1, 60, 61, 62, 1000 }) {
			final Path f = dir.resolve("r" + rps + ".tif");
			Files.write(f, written(w, h, rps));
			try (TiffStripReader r = TiffStripReader.open(f)) {
				assertNotNull(r, "rows per strip " + rps);
				final float[] row = new float[w];
				for (final int y : new int[] { 0, h - 1, Math.min(rps, h) - 1, Math.min(rps, h - 1) }) {
					r.read(0, y, w, 1, row);
					for (int x = 0; x < w; x++) assertEquals(1000 * y + x, row[x], 0, "rps " + rps + " row " + y);
				}
				final float[] two = new float[2 * 3];
				r.read(w - 3, h - 2, 3, 2, two);
				assertEquals(1000 * (h - 1) + w - 1, two[5], 0, "rps " + rps + ": the last pixel");
			}
		}
	}

	@Test
	void rowsPerStripZeroOrBeyondTheHeightMeansOneStrip(@TempDir final Path dir) throws Exception {
		final int w = 9, h = 7;
		for (final long rps : new long[] { 0, h + 1L, 0xffffffffL }) {
			final byte[] b = written(w, h, h);
			java.nio.ByteBuffer.wrap(b).order(java.nio.ByteOrder.LITTLE_ENDIAN).putInt(ROWS_PER_STRIP_VALUE, (int) rps);
			final Path f = dir.resolve("one" + rps + ".tif");
			Files.write(f, b);
			try (TiffStripReader r = TiffStripReader.open(f)) {
				assertNotNull(r, "rows per strip " + rps);
				final float[] row = new float[w];
				r.read(0, h - 1, w, 1, row);
				assertEquals(1000 * (h - 1) + w - 1, row[w - 1], 0, "rps " + rps);
			}
		}
		// several strips but a RowsPerStrip that says one: the strip table does not fit, ImageJ reads it instead
		final byte[] b = written(w, h, 3);
		java.nio.ByteBuffer.wrap(b).order(java.nio.ByteOrder.LITTLE_ENDIAN).putInt(ROWS_PER_STRIP_VALUE, 0);
		final Path f = dir.resolve("mismatch.tif");
		Files.write(f, b);
		assertNull(TiffStripReader.open(f));
	}

	@Test
	void aLastStripThatEndsOneBytePastTheFileIsRefused(@TempDir final Path dir) throws Exception {
		final byte[] b = written(11, 13, 4);
		final Path exact = dir.resolve("exact.tif"), cut = dir.resolve("cut.tif");
		Files.write(exact, b);
		Files.write(cut, java.util.Arrays.copyOf(b, b.length - 1));
		try (TiffStripReader r = TiffStripReader.open(exact)) {
			assertNotNull(r);
		}
		final org.overlaplens.OverlapLensException e = org.junit.jupiter.api.Assertions.assertThrows(
			org.overlaplens.OverlapLensException.class, () -> TiffStripReader.open(cut));
		assertEquals(cut + ": is truncated: its pixels end at byte " + b.length + " but the file has " + (b.length - 1) +
			" bytes (an incomplete copy?)", e.getMessage());
		// the last strip's offset (the 4th entry of the table after the 11-entry IFD) at the end of the file
		final byte[] past = b.clone();
		java.nio.ByteBuffer.wrap(past).order(java.nio.ByteOrder.LITTLE_ENDIAN).putInt(8 + 2 + 12 * 11 + 4 + 4 * 3,
			b.length);
		final Path f = dir.resolve("past.tif");
		Files.write(f, past);
		final org.overlaplens.OverlapLensException p = org.junit.jupiter.api.Assertions.assertThrows(
			org.overlaplens.OverlapLensException.class, () -> TiffStripReader.open(f));
		assertTrue(p.getMessage().startsWith(f + ": is truncated"), p.getMessage());
	}
}
