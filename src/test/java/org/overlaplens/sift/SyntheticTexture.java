package org.overlaplens.sift;

import java.util.SplittableRandom;

/**
 * A continuous, EM-like test specimen (Gaussian blobs like vesicles, blurred line segments like
 * membranes) that can be rendered at any shift and scale with independent noise, so that the true
 * position of every structure in every rendering is known. Test support, not a test.
 */
final class SyntheticTexture {

	private final double[] blobs; // x, y, sigma, amplitude
	private final double[] lines; // x0, y0, x1, y1, sigma, amplitude

	private SyntheticTexture(final double[] blobs, final double[] lines) {
		this.blobs = blobs;
		this.lines = lines;
	}

	/** Structures covering [0, width) x [0, height) in texture units, about one blob per 80 unit^2. */
	static SyntheticTexture random(final long seed, final double width, final double height) {
		return random(seed, width, height, 1);
	}

	/** As {@link #random(long, double, double)} with density times as many structures. */
	static SyntheticTexture random(final long seed, final double width, final double height, final double density) {
		final SplittableRandom rnd = new SplittableRandom(seed);
		final int nb = (int) (density * width * height / 80), nl = (int) (density * width * height / 1500);
		final double[] b = new double[4 * nb];
		for (int i = 0; i < nb; i++) {
			b[4 * i] = rnd.nextDouble() * width;
			b[4 * i + 1] = rnd.nextDouble() * height;
			b[4 * i + 2] = 1.2 + 4 * rnd.nextDouble() * rnd.nextDouble();
			b[4 * i + 3] = (rnd.nextDouble() < 0.7 ? -1 : 1) * (0.3 + 0.7 * rnd.nextDouble());
		}
		final double[] l = new double[6 * nl];
		for (int i = 0; i < nl; i++) {
			final double x = rnd.nextDouble() * width, y = rnd.nextDouble() * height;
			final double a = rnd.nextDouble() * Math.PI, len = 10 + 40 * rnd.nextDouble();
			l[6 * i] = x;
			l[6 * i + 1] = y;
			l[6 * i + 2] = x + len * Math.cos(a);
			l[6 * i + 3] = y + len * Math.sin(a);
			l[6 * i + 4] = 1 + rnd.nextDouble();
			l[6 * i + 5] = -(0.4 + 0.6 * rnd.nextDouble());
		}
		return new SyntheticTexture(b, l);
	}

	/**
	 * Renders image pixels p = scale * q + shift for texture points q (pixel centres at integers), on a
	 * background of 0.5 (range about 0..1), plus Gaussian noise of the given sd.
	 */
	float[] render(final int w, final int h, final double dx, final double dy, final double scale, final double noise,
		final long noiseSeed)
	{
		final float[] img = new float[w * h];
		java.util.Arrays.fill(img, 0.5f);
		for (int i = 0; i < blobs.length; i += 4) {
			final double cx = scale * blobs[i] + dx, cy = scale * blobs[i + 1] + dy, s = scale * blobs[i + 2];
			final double a = 0.25 * blobs[i + 3], r = 3.5 * s, k = -0.5 / (s * s);
			final int x0 = Math.max(0, (int) Math.ceil(cx - r)), x1 = Math.min(w - 1, (int) Math.floor(cx + r));
			final int y0 = Math.max(0, (int) Math.ceil(cy - r)), y1 = Math.min(h - 1, (int) Math.floor(cy + r));
			for (int y = y0; y <= y1; y++) {
				final double ey = (y - cy) * (y - cy);
				for (int x = x0; x <= x1; x++)
					img[y * w + x] += (float) (a * Math.exp(k * ((x - cx) * (x - cx) + ey)));
			}
		}
		for (int i = 0; i < lines.length; i += 6) {
			final double ax = scale * lines[i] + dx, ay = scale * lines[i + 1] + dy;
			final double bx = scale * lines[i + 2] + dx, by = scale * lines[i + 3] + dy;
			final double s = scale * lines[i + 4], a = 0.25 * lines[i + 5], r = 3.5 * s, k = -0.5 / (s * s);
			final double vx = bx - ax, vy = by - ay, len2 = vx * vx + vy * vy;
			final int x0 = Math.max(0, (int) Math.ceil(Math.min(ax, bx) - r));
			final int x1 = Math.min(w - 1, (int) Math.floor(Math.max(ax, bx) + r));
			final int y0 = Math.max(0, (int) Math.ceil(Math.min(ay, by) - r));
			final int y1 = Math.min(h - 1, (int) Math.floor(Math.max(ay, by) + r));
			for (int y = y0; y <= y1; y++)
				for (int x = x0; x <= x1; x++) {
					final double t = Math.max(0, Math.min(1, ((x - ax) * vx + (y - ay) * vy) / len2));
					final double ex = x - ax - t * vx, ey = y - ay - t * vy;
					final double d2 = ex * ex + ey * ey;
					if (d2 < r * r) img[y * w + x] += (float) (a * Math.exp(k * d2));
				}
		}
		if (noise > 0) {
			final SplittableRandom rnd = new SplittableRandom(noiseSeed);
			for (int i = 0; i < img.length; i++)
				img[i] += (float) (noise * gaussian(rnd));
		}
		return img;
	}

	private static double gaussian(final SplittableRandom rnd) {
		// Box-Muller, one value per call (test support: simplicity over speed).
		final double u = 1 - rnd.nextDouble(), v = rnd.nextDouble();
		return Math.sqrt(-2 * Math.log(u)) * Math.cos(2 * Math.PI * v);
	}
}
