package org.overlaplens.sift;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;
import org.overlaplens.util.Parallel;

class GaussianBlurTest {

	@Test
	void kernelIsNormalisedAndMirrorReflects() {
		final float[] k = GaussianBlur.kernel(2.0);
		double sum = k[0];
		for (int i = 1; i < k.length; i++)
			sum += 2 * k[i];
		assertEquals(1, sum, 1e-6);
		assertEquals(1, GaussianBlur.mirror(-1, 10));
		assertEquals(8, GaussianBlur.mirror(10, 10));
		assertEquals(0, GaussianBlur.mirror(-5, 1));
	}

	@Test
	void blurOfAnImpulseHasTheRequestedVarianceAndSameResultOnAnyThreadCount() {
		final int w = 81, h = 61;
		final float[] img = new float[w * h];
		img[30 * w + 40] = 1;
		final float[] one = new float[w * h], three = new float[w * h];
		try (Parallel p1 = new Parallel(1); Parallel p3 = new Parallel(3)) {
			GaussianBlur.blur(img, one, GaussianBlur.scratch(w, h), w, h, 3.0, p1);
			GaussianBlur.blur(img, three, GaussianBlur.scratch(w, h), w, h, 3.0, p3);
		}
		double s = 0, vx = 0, vy = 0;
		for (int y = 0; y < h; y++)
			for (int x = 0; x < w; x++) {
				final double v = one[y * w + x];
				s += v;
				vx += v * (x - 40) * (x - 40);
				vy += v * (y - 30) * (y - 30);
				assertEquals(Float.floatToIntBits(one[y * w + x]), Float.floatToIntBits(three[y * w + x]));
			}
		assertEquals(1, s, 1e-5);
		// Truncation at 3.5 sigma removes a little of the variance.
		assertEquals(9, vx / s, 0.1);
		assertEquals(9, vy / s, 0.1);
	}

	@Test
	void kernelRadiusOnAndAboveItsBoundAndBadSigmasRefused() {
		assertEquals(8, GaussianBlur.kernel(2).length, "3.5 * 2 = 7 exactly: radius 7");
		assertEquals(9, GaussianBlur.kernel(Math.nextUp(2.0)).length, "a hair above: radius 8");
		assertEquals(2, GaussianBlur.kernel(Double.MIN_VALUE).length, "radius at least 1");
		for (final double bad : new double[] { 0, -0.0, -1, Double.NaN, Double.POSITIVE_INFINITY, Math.nextUp(
			GaussianBlur.MAX_SIGMA) })
			assertThrows(IllegalArgumentException.class, () -> GaussianBlur.kernel(bad), "sigma " + bad);
	}
}
