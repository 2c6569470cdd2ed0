package org.overlaplens.image;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;

import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;
import org.overlaplens.synth.TextureLayer;

class TextureImagesTest {

	static final Path ISBI = Paths.get("../shared/data/isbi2012-sstem");

	@Test
	void loadsTheRealSsTemImages() {
		Assumptions.assumeTrue(Files.isDirectory(ISBI), "../shared/data/isbi2012-sstem is absent; skipping");
		final TextureLayer t = TextureImages.load(ISBI, 1);
		// five 512 px images side by side: normalised values over the whole joined strip
		double sum = 0, sum2 = 0;
		int n = 0;
		for (int y = 0; y < 512; y += 3) for (int x = 0; x < 5 * 512; x += 3) {
			final double v = t.value(x, y);
			assertTrue(Double.isFinite(v));
			sum += v;
			sum2 += v * v;
			n++;
		}
		assertEquals(0, sum / n, 0.05);
		assertEquals(1, Math.sqrt(sum2 / n), 0.05);
		// mirrored beyond the strip: x = 2 * 2560 - 1 - x
		assertEquals(t.value(100, 50), t.value(2 * 2560 - 1 - 100, 50), 1e-9);
	}

	@Test
	void refusesAFolderWithoutImages(@TempDir final Path dir) {
		assertThrows(OverlapLensException.class, () -> TextureImages.load(dir, 1));
		assertThrows(OverlapLensException.class, () -> TextureImages.load(dir.resolve("missing"), 1));
	}
}
