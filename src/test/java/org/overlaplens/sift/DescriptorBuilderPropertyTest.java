package org.overlaplens.sift;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;
import org.overlaplens.util.Parallel;

/**
 * Seeded property loops over SIFT's two per-keypoint builders ({@link DescriptorBuilder},
 * {@link OrientationHistogram}) on random gradient fields, keypoints anywhere (image borders and outside
 * included), scales from a fraction of a pixel to more than the image, and orientations on and around the
 * wrap points. Properties: no exception, OpenCV's descriptor units, orientations in [-pi, pi), and the
 * same bytes from a fresh builder as from a reused one. A failure message names the seed and the case.
 */
class DescriptorBuilderPropertyTest {

	private static final float PI_F = (float) Math.PI;

	/** Euclidean norm of the descriptor's bytes (unsigned). */
	static double norm(final byte[] d) {
		double n2 = 0;
		for (final byte b : d)
			n2 += (b & 0xff) * (b & 0xff);
		return Math.sqrt(n2);
	}

	/**
	 * OpenCV's units: all zero (nothing in the window), or norm 512 up to rounding (0.5 per value) - or below
	 * it where clipping left few large values that then saturated at 255.
	 */
	static boolean hasOpenCvNorm(final byte[] d) {
		int max = 0;
		for (final byte b : d)
			max = Math.max(max, b & 0xff);
		final double n = norm(d), tol = 0.5 * Math.sqrt(d.length) + 0.5;
		if (max == 0) return true;
		return max < 255 ? Math.abs(n - 512) <= tol : n <= 512 + tol;
	}

	/** A gradient field of one of several kinds: texture, ramp, step, flat, huge values, random angles. */
	private static GradientField randomField(final SplittableRandom rnd, final int w, final int h) {
		final int kind = rnd.nextInt(6);
		if (kind == 5) {
			// arbitrary magnitudes and angles, the wrap points -pi, pi, 0 and -0 included
			final float[] mag = new float[w * h], ang = new float[w * h];
			final float[] special = { -PI_F, PI_F, 0f, -0f, Math.nextDown(PI_F), Math.nextUp(-PI_F) };
			for (int i = 0; i < w * h; i++) {
				mag[i] = rnd.nextInt(4) == 0 ? 0 : (float) (rnd.nextDouble() * (rnd.nextBoolean() ? 1 : 1e6));
				ang[i] = rnd.nextInt(3) == 0 ? special[rnd.nextInt(special.length)] :
					(float) (rnd.nextDouble(-Math.PI, Math.PI));
			}
			return new GradientField(w, h, mag, ang);
		}
		final float[] img = new float[w * h];
		final double a = rnd.nextDouble(-1, 1), b = rnd.nextDouble(-1, 1);
		for (int y = 0; y < h; y++)
			for (int x = 0; x < w; x++) {
				final float v;
				switch (kind) {
					case 0: v = (float) rnd.nextDouble(); break;
					case 1: v = (float) (0.01 * (a * x + b * y)); break;
					case 2: v = a * (x - w / 2.0) + b * (y - h / 2.0) > 0 ? 1 : 0; break;
					case 3: v = 0.5f; break;
					default: v = (float) (Sift.INTENSITY_LIMIT * (rnd.nextBoolean() ? 1 : -1)); break;
				}
				img[y * w + x] = v;
			}
		try (Parallel par = new Parallel(1)) {
			return GradientField.of(img, w, h, new float[w * h], new float[w * h], par);
		}
	}

	private static double randomOrientation(final SplittableRandom rnd) {
		final double[] special = { 0, -0.0, Math.PI, -Math.PI, Math.nextDown(Math.PI), Math.nextUp(-Math.PI),
			Double.MIN_VALUE, -Double.MIN_VALUE, Math.PI / 2, 7 * Math.PI, -3 * Math.PI };
		return rnd.nextInt(3) == 0 ? special[rnd.nextInt(special.length)] : rnd.nextDouble(-Math.PI, Math.PI);
	}

	/**
	 * A keypoint anywhere from a few pixels outside the field to inside it; its scale log-uniform from 0.05 to
	 * 60 px, sometimes 1e12 to Double.MAX_VALUE (window radii beyond int) or Double.MIN_VALUE, or one that puts the row or column next to it on a bin bound or a hair inside it (nextDown),
	 * the edge of the reported crash.
	 */
	private static Keypoint randomKeypoint(final SplittableRandom rnd, final int w, final int h, final int d) {
		final int px = rnd.nextInt(-3, w + 3), py = rnd.nextInt(-3, h + 3);
		double sigma = Math.exp(rnd.nextDouble(Math.log(0.05), Math.log(60)));
		if (rnd.nextInt(20) == 0) sigma = new double[] { 1e10, 1e12, 1e300, Double.MAX_VALUE, Double.MIN_VALUE }[rnd.nextInt(5)];
		else if (rnd.nextInt(4) == 0) {
			// perPixel = (bound - half) / i for an offset i, then nudged down one float ulp or not
			final float half = d / 2f - 0.5f;
			final int bound = rnd.nextInt(0, d + 1), i = rnd.nextInt(1, 4);
			float perPixel = (bound - half) / i;
			if (rnd.nextBoolean()) perPixel = Math.nextDown(perPixel);
			if (perPixel > 0) sigma = 1 / (3.0 * perPixel);
		}
		return new Keypoint(px, py, 1, px + rnd.nextDouble(-0.5, 0.5), py + rnd.nextDouble(-0.5, 0.5), sigma);
	}

	@Test
	void descriptorsAreFiniteNormedAndDeterministicForAnyFieldKeypointAndOrientation() {
		final SplittableRandom rnd = new SplittableRandom(20261216);
		final DescriptorBuilder reused = new DescriptorBuilder(4, 8);
		for (int t = 0; t < 1500; t++) {
			final int w = rnd.nextInt(3, 72), h = rnd.nextInt(3, 72);
			final GradientField g = randomField(rnd, w, h);
			final Keypoint k = randomKeypoint(rnd, w, h, 4);
			final double ori = randomOrientation(rnd);
			final String at = "case " + t + ": " + w + " x " + h + " field, keypoint (" + k.px + "," + k.py +
				") sigma " + k.sigma + ", orientation " + ori;
			final byte[] d = reused.describe(g, k, ori);
			assertEquals(128, d.length, at);
			assertTrue(hasOpenCvNorm(d), at + ": norm " + norm(d));
			assertArrayEquals(d, new DescriptorBuilder(4, 8).describe(g, k, ori), at + ": fresh builder differs");
			if (ori == 0) {
				// the general path at no visible rotation bins every pixel where the upright one does
				final byte[] r = reused.describe(g, k, Double.MIN_VALUE);
				for (int i = 0; i < 128; i++)
					assertTrue(Math.abs((d[i] & 0xff) - (r[i] & 0xff)) <= 1, at + ": rotated path differs at " + i);
			}
		}
	}

	@Test
	void otherGridSizesKeepTheirLengthAndUnits() {
		final SplittableRandom rnd = new SplittableRandom(7);
		for (int t = 0; t < 300; t++) {
			final int d = rnd.nextInt(1, 9), n = rnd.nextInt(2, 37);
			final int w = rnd.nextInt(3, 48), h = rnd.nextInt(3, 48);
			final GradientField g = randomField(rnd, w, h);
			final Keypoint k = randomKeypoint(rnd, w, h, d);
			final double ori = randomOrientation(rnd);
			final byte[] desc = new DescriptorBuilder(d, n).describe(g, k, ori);
			final String at = "case " + t + ": " + d + " x " + d + " x " + n + ", keypoint (" + k.px + "," + k.py +
				") sigma " + k.sigma + ", orientation " + ori;
			assertEquals(d * d * n, desc.length, at);
			assertTrue(hasOpenCvNorm(desc), at + ": norm " + norm(desc));
		}
	}

	@Test
	void orientationsLieInTheHalfOpenTurnAndRepeat() {
		final SplittableRandom rnd = new SplittableRandom(99);
		final OrientationHistogram reused = new OrientationHistogram();
		final double[] out = new double[OrientationHistogram.BINS], again = new double[OrientationHistogram.BINS];
		for (int t = 0; t < 1500; t++) {
			final int w = rnd.nextInt(3, 72), h = rnd.nextInt(3, 72);
			final GradientField g = randomField(rnd, w, h);
			final Keypoint k = randomKeypoint(rnd, w, h, 4);
			final String at = "case " + t + ": keypoint (" + k.px + "," + k.py + ") sigma " + k.sigma;
			final int n = reused.assign(g, k, out);
			assertTrue(n >= 0 && n <= OrientationHistogram.BINS / 2, at + ": " + n + " orientations");
			for (int i = 0; i < n; i++)
				assertTrue(out[i] >= -Math.PI && out[i] < Math.PI, at + ": orientation " + out[i]);
			assertEquals(n, new OrientationHistogram().assign(g, k, again), at);
			for (int i = 0; i < n; i++)
				assertEquals(out[i], again[i], at);
		}
	}
}
