package org.overlaplens.sift;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.overlaplens.util.Parallel;

class DescriptorBuilderTest {

	private static GradientField field(final float[] img, final int w, final int h) {
		try (Parallel par = new Parallel(1)) {
			return GradientField.of(img, w, h, new float[w * h], new float[w * h], par);
		}
	}

	@Test
	void uprightShortcutEqualsTheRotatedPathAtZeroAngle() {
		final int w = 96, h = 96;
		final float[] img = SyntheticTexture.random(3, 96, 96).render(w, h, 0, 0, 1, 0.01, 1);
		final GradientField g = field(img, w, h);
		final DescriptorBuilder b = new DescriptorBuilder(4, 8);
		final Keypoint k = new Keypoint(48, 47, 2, 48.2, 46.9, 2.6);
		final byte[] upright = b.describe(g, k, 0);
		final byte[] rotated = b.describe(g, k, 1e-9); // takes the general path, no visible rotation
		int maxDiff = 0;
		for (int i = 0; i < 128; i++)
			maxDiff = Math.max(maxDiff, Math.abs((upright[i] & 0xff) - (rotated[i] & 0xff)));
		assertTrue(maxDiff <= 1, "max byte difference " + maxDiff);
	}

	@Test
	void descriptorHasOpenCvNormAndClipping() {
		final int w = 96, h = 96;
		final float[] img = SyntheticTexture.random(4, 96, 96).render(w, h, 0, 0, 1, 0.01, 1);
		final DescriptorBuilder b = new DescriptorBuilder(4, 8);
		final byte[] d = b.describe(field(img, w, h), new Keypoint(40, 50, 1, 40, 50, 2.0), 0.7);
		double norm2 = 0;
		int max = 0;
		for (final byte v : d) {
			norm2 += (v & 0xff) * (v & 0xff);
			max = Math.max(max, v & 0xff);
		}
		// Norm 512 up to rounding; no bin above 0.2 of the norm before renormalisation (about 0.2 * 512 /
		// the clipped norm, so < 255 always and well below it for a textured patch).
		assertEquals(512, Math.sqrt(norm2), 3);
		assertTrue(max < 255 && max > 40, "max bin " + max);
	}

	@Test
	void aStepEdgeFillsTheBinOfItsGradientDirection() {
		final int w = 64, h = 64;
		final float[] img = new float[w * h];
		for (int y = 0; y < h; y++)
			for (int x = 0; x < w; x++)
				img[y * w + x] = x >= 32 ? 1 : 0; // gradient along +x: direction 0
		final byte[] d = new DescriptorBuilder(4, 8).describe(field(img, w, h), new Keypoint(32, 32, 1, 32, 32, 2), 0);
		int inBin0 = 0, total = 0;
		for (int i = 0; i < 128; i++) {
			total += d[i] & 0xff;
			if (i % 8 == 0) inBin0 += d[i] & 0xff;
		}
		assertEquals(total, inBin0, "all weight in orientation bin 0");
	}

	/**
	 * A keypoint whose window puts the row below it at spatial bin coordinate Math.nextDown(4f), a hair
	 * inside the 4 x 4 grid: (float) (1 / histWidth) = nextDown(2.5f), plus the half-grid 1.5, is exactly
	 * nextDown(4f). Seen on real montages as ArrayIndexOutOfBoundsException (index 363 of 360).
	 */
	private static Keypoint atBinEdge() {
		final double histWidth = 1 / (double) Math.nextDown(2.5f);
		return new Keypoint(8, 8, 1, 8, 8, histWidth / 3);
	}

	private static GradientField ramp(final int w, final int h) {
		final float[] img = new float[w * h];
		for (int y = 0; y < h; y++)
			for (int x = 0; x < w; x++)
				img[y * w + x] = 0.01f * x + 0.02f * y;
		return field(img, w, h);
	}

	@Test
	void aPixelAHairInsideTheLastSpatialBinIsBinnedInsideTheHistogram() {
		final Keypoint k = atBinEdge();
		assertEquals(Math.nextDown(4f), (float) (1 / (3 * k.sigma)) + (4 / 2f - 0.5f), "the constructed edge");
		final GradientField g = ramp(17, 17);
		final DescriptorBuilder b = new DescriptorBuilder(4, 8);
		final byte[] upright = b.describe(g, k, 0); // accumulateUpright
		final byte[] rotated = b.describe(g, k, Double.MIN_VALUE); // add(), same bins: cos = 1, sin = 0
		assertEquals(128, upright.length);
		assertArrayEquals(upright, rotated);
	}

	@Test
	void binFloorIsTheExactFloorOnEveryBound() {
		for (int d = 1; d <= 8; d++) {
			assertEquals(d - 1, DescriptorBuilder.binFloor(Math.nextDown((float) d)), "nextDown(" + d + ")");
			assertEquals(d - 1, DescriptorBuilder.binFloor(d - 1f), "on " + (d - 1));
		}
		assertEquals(0, DescriptorBuilder.binFloor(-0f));
		assertEquals(-1, DescriptorBuilder.binFloor(Math.nextUp(-1f)));
		assertEquals(-1, DescriptorBuilder.binFloor(-Float.MIN_VALUE));
	}

	@Test
	void orientationsBeyondOneTurnGiveTheSameDescriptorAsTheirPrincipalValue() {
		final int w = 64, h = 64;
		final float[] img = SyntheticTexture.random(5, 64, 64).render(w, h, 0, 0, 1, 0.01, 1);
		final GradientField g = field(img, w, h);
		final DescriptorBuilder b = new DescriptorBuilder(4, 8);
		final Keypoint k = new Keypoint(32, 32, 1, 32, 32, 2.0);
		final byte[] ref = b.describe(g, k, 0.5);
		final byte[] turned = b.describe(g, k, 0.5 + 6 * Math.PI);
		int maxDiff = 0;
		for (int i = 0; i < 128; i++)
			maxDiff = Math.max(maxDiff, Math.abs((ref[i] & 0xff) - (turned[i] & 0xff)));
		assertTrue(maxDiff <= 1, "max byte difference " + maxDiff);
		assertArrayEquals(b.describe(g, k, 0), b.describe(g, k, -0.0), "negative zero is upright");
		assertThrows(IllegalArgumentException.class, () -> b.describe(g, k, Double.NaN));
		assertThrows(IllegalArgumentException.class, () -> b.describe(g, k, Double.POSITIVE_INFINITY));
	}
}
