package org.overlaplens.synth;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

class SpecimenTest {

	@Test
	void isDeterministicForASeedAndDiffersBetweenSeeds() {
		final Specimen.Sampler a = new Specimen(4).sampler(), b = new Specimen(4).sampler(), c = new Specimen(5).sampler();
		final SplittableRandom random = new SplittableRandom(1);
		int differ = 0;
		for (int i = 0; i < 2000; i++) {
			final double x = random.nextDouble(-5e4, 5e4), y = random.nextDouble(-5e4, 5e4);
			final double v = a.value(x, y);
			assertTrue(v >= 0 && v <= 1);
			assertEquals(v, b.value(x, y));
			if (Math.abs(v - c.value(x, y)) > 0.01) differ++;
		}
		assertTrue(differ > 1500, "another seed must give other tissue: " + differ);
	}

	@Test
	void isContinuous() {
		final Specimen.Sampler s = new Specimen(6).sampler();
		final SplittableRandom random = new SplittableRandom(2);
		int jumps = 0;
		double worst = 0;
		for (int i = 0; i < 20000; i++) {
			final double x = random.nextDouble(0, 30000), y = random.nextDouble(0, 30000);
			final double d = Math.abs(s.value(x, y) - s.value(x + 1e-3, y - 1e-3));
			worst = Math.max(worst, d);
			if (d > 0.005) jumps++;
		}
		// steepest profiles are ~0.5 per px, so 1e-3 px moves the value by < 1e-3 where it is continuous
		assertTrue(jumps <= 2, jumps + " jumps, worst " + worst);
	}

	@Test
	void hasEmLikeContrastAtFineAndCoarseScales() {
		final Specimen.Sampler s = new Specimen(8).sampler();
		final int n = 256;
		double sum = 0, sum2 = 0, fine = 0, coarse = 0;
		int dark = 0;
		for (int y = 0; y < n; y++) for (int x = 0; x < n; x++) {
			final double v = s.value(4 * x, 4 * y);
			sum += v;
			sum2 += v * v;
			if (v < 0.4) dark++;
			fine += sq(s.value(4 * x + 2, 4 * y) - v);
			coarse += sq(s.value(4 * x + 60, 4 * y + 40) - v);
		}
		final int count = n * n;
		final double mean = sum / count, sd = Math.sqrt(sum2 / count - mean * mean);
		assertTrue(mean > 0.45 && mean < 0.8, "bright background: mean " + mean);
		assertTrue(sd > 0.06, "contrast: sd " + sd);
		assertTrue(dark > count / 200 && dark < count / 4, "some dark membranes/organelles: " + dark);
		// detail at 2 px and structure at ~70 px both carry a good part of the variance
		assertTrue(Math.sqrt(fine / count) > 0.04, "fine detail " + Math.sqrt(fine / count));
		assertTrue(Math.sqrt(coarse / count) > 0.07, "coarse structure " + Math.sqrt(coarse / count));
	}

	@Test
	void textureLayerModulatesTheSpecimen() {
		final float[] img = new float[64 * 32];
		for (int i = 0; i < img.length; i++) img[i] = (i * 37 % 101);
		final TextureLayer t = new TextureLayer(img, 64, 32, 1.5);
		final Specimen.Sampler plain = new Specimen(3).sampler(), textured = new Specimen(3, t, 0.3).sampler();
		double diff = 0;
		for (int i = 0; i < 1000; i++) diff += Math.abs(plain.value(i * 1.7, i * 0.9) - textured.value(i * 1.7, i * 0.9));
		assertTrue(diff / 1000 > 0.02, "texture must show: " + diff / 1000);
	}

	static double sq(final double v) {
		return v * v;
	}
}
