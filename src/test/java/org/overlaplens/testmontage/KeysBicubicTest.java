package org.overlaplens.testmontage;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class KeysBicubicTest {

	@Test
	void kernelIsOneAtZeroAndZeroAtOtherIntegers() {
		assertEquals(1, KeysBicubic.kernel(0), 0);
		for (final double t : new double[] { -2, -1, 1, 2, 3 }) assertEquals(0, KeysBicubic.kernel(t), 1e-15, "at " + t);
		// the four weights of any sub-pixel position sum to 1 (a flat image stays flat)
		for (final double f : new double[] { 0.1, 0.37, 0.5, 0.93 })
			assertEquals(1, KeysBicubic.kernel(f + 1) + KeysBicubic.kernel(f) + KeysBicubic.kernel(f - 1) + KeysBicubic
				.kernel(f - 2), 1e-12);
	}

	@Test
	void interpolatesSamplesExactlyAndReproducesQuadratics() {
		final int w = 12, h = 10;
		final float[] px = new float[w * h];
		for (int y = 0; y < h; y++) for (int x = 0; x < w; x++) px[y * w + x] = (float) q(x, y);
		final KeysBicubic k = new KeysBicubic(px, w, h);
		assertEquals(q(5, 4), k.sample(5, 4), 1e-4);
		// Keys' a = -1/2 kernel is exact for polynomials up to degree 2 (away from the mirrored border)
		for (final double[] p : new double[][] { { 4.3, 5.7 }, { 6.5, 3.25 }, { 2.01, 6.99 } })
			assertEquals(q(p[0], p[1]), k.sample(p[0], p[1]), 1e-3, p[0] + "," + p[1]);
	}

	private static double q(final double x, final double y) {
		return 0.5 * x * x - 0.3 * x * y + 0.2 * y * y + 2 * x - y + 3;
	}

	@Test
	void mirrorsWithoutRepeatingTheEdgeSample() {
		// n = 4: ... 2 1 | 0 1 2 3 | 2 1 0 | 1 ...
		final int[] want = { 2, 1, 0, 1, 2, 3, 2, 1, 0, 1 };
		for (int i = -2; i < 8; i++) assertEquals(want[i + 2], KeysBicubic.reflect(i, 4), "index " + i);
		final float[] px = { 0, 1, 2, 3, 0, 1, 2, 3 };
		final KeysBicubic k = new KeysBicubic(px, 4, 2);
		// across the left border the raster continues as its mirror image, so the value is symmetric
		assertEquals(k.sample(0.4, 0), k.sample(-0.4, 0), 1e-6);
	}
}
