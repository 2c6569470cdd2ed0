package org.overlaplens.testmontage;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.Collections;
import java.util.Random;

import org.junit.jupiter.api.Test;

class MosaicSpecimenTest {

	/** Images of constant +1 and -1: a seam between blocks would be a jump of 2 x CONTRAST; a 32 px blend at most ~0.2 x. */
	@Test
	void blocksCrossFadeWithoutASeam() {
		final int s = 128;
		final float[] plus = new float[s * s], minus = new float[s * s];
		Arrays.fill(plus, 1);
		Arrays.fill(minus, -1);
		final EmTextures t = new EmTextures(Arrays.asList(plus, minus), s, false);
		final int w = 700, h = 300;
		final MosaicSpecimen m = new MosaicSpecimen(t, 10, 20, w, h, 3, Collections.emptyList());
		double jump = 0, lo = 1, hi = 0;
		for (int y = 0; y < h; y++) for (int x = 0; x + 1 < w; x++) {
			final double v = m.value(10 + x, 20 + y);
			jump = Math.max(jump, Math.abs(m.value(11 + x, 20 + y) - v));
			if (y + 1 < h) jump = Math.max(jump, Math.abs(m.value(10 + x, 21 + y) - v));
			lo = Math.min(lo, v);
			hi = Math.max(hi, v);
		}
		assertTrue(hi - lo > 1.5 * MosaicSpecimen.CONTRAST, "both images appear: " + lo + ".." + hi);
		assertTrue(jump < 0.3 * MosaicSpecimen.CONTRAST, "largest step between neighbours " + jump);
	}

	/** White-noise images: the cross-fade is renormalised, so the contrast is the same in the blend zones. */
	@Test
	void contrastDoesNotDipWhereBlocksBlend() {
		final int s = 128;
		final Random random = new Random(1);
		final float[][] img = new float[4][s * s];
		for (final float[] i : img) for (int k = 0; k < i.length; k++) i[k] = (float) random.nextGaussian();
		final EmTextures t = new EmTextures(Arrays.asList(img), s, false);
		final int w = 600, h = 2000;
		final MosaicSpecimen m = new MosaicSpecimen(t, 0, 0, w, h, 5, Collections.emptyList());
		double min = Double.POSITIVE_INFINITY, max = 0;
		for (int x = 0; x < w; x += 3) {
			double sum = 0, sum2 = 0;
			for (int y = 0; y < h; y++) {
				final double v = (m.value(x, y) - 0.5) / MosaicSpecimen.CONTRAST;
				sum += v;
				sum2 += v * v;
			}
			final double sd = Math.sqrt(sum2 / h - (sum / h) * (sum / h));
			min = Math.min(min, sd);
			max = Math.max(max, sd);
		}
		assertTrue(min > 0.85 * max, "sd of a column " + min + ".." + max);
	}

	@Test
	void defectsReplaceTheTextureInTheirRectangle() {
		final EmTextures t = EmTextures.procedural(128, 2, 1);
		final MosaicSpecimen.Defect blank = new MosaicSpecimen.Defect(MosaicSpecimen.DefectKind.BLANK, 50, 50, 40, 30, 0);
		final MosaicSpecimen m = new MosaicSpecimen(t, 0, 0, 200, 200, 1, Collections.singletonList(blank));
		assertEquals(0.55, m.value(70, 65), 1e-6, "inside the blank region");
		assertTrue(Math.abs(m.value(150, 150) - 0.55) > 1e-3 || Math.abs(m.value(151, 150) - 0.55) > 1e-3, "texture outside");
	}
}
