package org.overlaplens.sift;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;
import org.overlaplens.util.Parallel;

class GradientFieldTest {

	@Test
	void fastAtan2IsAccurateEverywhere() {
		final SplittableRandom rnd = new SplittableRandom(1);
		double worst = 0;
		for (int i = 0; i < 100000; i++) {
			final float y = (float) (rnd.nextDouble() * 2 - 1), x = (float) (rnd.nextDouble() * 2 - 1);
			worst = Math.max(worst, Math.abs(GradientField.atan2(y, x) - Math.atan2(y, x)));
		}
		assertEquals(0, worst, 2e-5);
		assertEquals(Math.PI / 2, GradientField.atan2(1, 0), 1e-6);
		assertEquals(Math.PI, GradientField.atan2(0, -1), 1e-6);
		assertEquals(0, GradientField.atan2(0, 0));
	}

	@Test
	void gradientOfARampPointsDownTheRows() {
		final int w = 8, h = 6;
		final float[] img = new float[w * h];
		for (int y = 0; y < h; y++)
			for (int x = 0; x < w; x++)
				img[y * w + x] = 3 * y;
		try (Parallel par = new Parallel(2)) {
			final GradientField g = GradientField.of(img, w, h, new float[w * h], new float[w * h], par);
			assertEquals(6, g.magnitude[2 * w + 3], 1e-6); // central difference, not halved
			assertEquals(Math.PI / 2, g.angle[2 * w + 3], 1e-5); // +y: rows grow downwards
			assertEquals(0, g.magnitude[0]);
		}
	}
}
