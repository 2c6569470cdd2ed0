package org.overlaplens.synth;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

class TextureLayerTest {

	@Test
	void isNormalisedAndMirroredAcrossItsEdges() {
		final float[] img = new float[4 * 3];
		for (int i = 0; i < img.length; i++) img[i] = 10 + i;
		final TextureLayer t = new TextureLayer(img, 4, 3, 1);
		double sum = 0, sum2 = 0;
		for (int y = 0; y < 3; y++) for (int x = 0; x < 4; x++) {
			final double v = t.value(x, y);
			sum += v;
			sum2 += v * v;
		}
		assertEquals(0, sum / 12, 1e-6);
		assertEquals(1, sum2 / 12, 1e-6);
		// mirrored: pixel -1 repeats pixel 0, pixel 4 repeats pixel 3, period 8
		assertEquals(t.value(0, 1), t.value(-1, 1), 1e-12);
		assertEquals(t.value(3, 1), t.value(4, 1), 1e-12);
		assertEquals(t.value(2, 1), t.value(2 + 8, 1 + 6), 1e-12);
		assertEquals(0.5 * (t.value(1, 0) + t.value(2, 0)), t.value(1.5, 0), 1e-9);
		assertEquals(0, TextureLayer.mirror(-1, 5));
		assertEquals(4, TextureLayer.mirror(5, 5));
	}

	@Test
	void joinsImagesSideBySide() {
		final float[] a = { 1, 2, 3, 4 }, b = { 5, 6, 7, 8 };
		final float[] j = TextureLayer.joinSideBySide(new float[][] { a, b }, new int[] { 2, 2 }, 2);
		// the second image is mirrored left-right so values meet at the seam
		assertEquals(java.util.Arrays.toString(new float[] { 1, 2, 6, 5, 3, 4, 8, 7 }), java.util.Arrays.toString(j));
		assertThrows(IllegalArgumentException.class, () -> new TextureLayer(new float[3], 2, 2, 1));
	}
}
