package org.overlaplens.sift;

import static org.junit.jupiter.api.Assertions.assertEquals;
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
}
