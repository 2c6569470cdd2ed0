package org.overlaplens.image;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;
import org.overlaplens.util.AtomicFiles;

class GreyTileImageTest {

	@TempDir
	Path dir;

	@Test
	void writesStripsAndReadsRowsBackAt8And16Bit() {
		for (final int bits : new int[] { 8, 16 }) {
			final int w = 37, h = 23;
			final Path f = dir.resolve("t" + bits + ".tif");
			AtomicFiles.write(f, GreyTileImage.tiff(w, h, bits, 5, (y0, rows, px) -> {
				for (int r = 0; r < rows; r++) for (int x = 0; x < w; x++) px[r * w + x] = (short) (((y0 + r) * 7 + x * 3) %
					(bits == 8 ? 256 : 60000));
			}));
			try (GreyTileImage g = GreyTileImage.open(f)) {
				assertEquals(w, g.width);
				assertEquals(h, g.height);
				assertEquals(bits, g.bitDepth);
				final float[] rows = new float[3 * w];
				g.readRows(10, 3, rows);
				for (int r = 0; r < 3; r++) for (int x = 0; x < w; x++)
					assertEquals(((10 + r) * 7 + x * 3) % (bits == 8 ? 256 : 60000), rows[r * w + x], 0);
			}
		}
	}

	@Test
	void aMissingImageIsOneLineNamingIt() {
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> GreyTileImage.open(dir.resolve(
			"nope.tif")));
		assertTrue(e.getMessage().endsWith("nope.tif: no such image file"), e.getMessage());
	}

	@Test
	void aTiffOnWhichImageJHangsIsRefusedNotWaitedFor() throws Exception {
		// FeaturesPipelineFuzzTest's finding: its next-IFD offset points far past the end of the file
		final Path f = dir.resolve("hang.tif");
		try (java.io.InputStream in = getClass().getResourceAsStream(
			"/org/overlaplens/pipeline/FeaturesPipelineFuzzTestInputs/run/ifd_past_end_hang"))
		{
			Files.write(f, in.readAllBytes());
		}
		final OverlapLensException e = org.junit.jupiter.api.Assertions.assertTimeoutPreemptively(java.time.Duration
			.ofSeconds(20), () -> assertThrows(OverlapLensException.class, () -> GreyTileImage.open(f)));
		assertTrue(e.getMessage().startsWith(f.toString()), e.getMessage());
	}
}
