package org.overlaplens.sift;

import java.util.ArrayList;
import java.util.List;
import org.overlaplens.util.Parallel;

/**
 * One octave of Lowe's scale space: steps + 3 Gaussian levels with blur initialSigma * 2^(s / steps)
 * (in this octave's pixels) and their steps + 2 differences. The next octave starts from level
 * {@code steps} (twice the first blur) taken at every other pixel, so its pixel i sits on pixel 2i.
 */
final class Octave {

	final int index, width, height;
	/**
	 * Where this octave's pixel (0, 0) lies in the octave of the whole region: 0, 0 unless it is one chunk of it
	 * ({@link Sift}'s first octave, in chunks); keypoint positions are given in the whole octave's pixels.
	 */
	final int originX, originY;
	/** Source pixels per octave pixel (2^index, halved when the input was upsampled). */
	final double pixelSize;
	final float[][] gauss, dog;

	private Octave(final int index, final int width, final int height, final int originX, final int originY,
		final double pixelSize, final float[][] gauss, final float[][] dog)
	{
		this.index = index;
		this.width = width;
		this.height = height;
		this.originX = originX;
		this.originY = originY;
		this.pixelSize = pixelSize;
		this.gauss = gauss;
		this.dog = dog;
	}

	static Octave build(final int index, final float[] base, final int w, final int h, final double pixelSize,
		final SiftParameters p, final Parallel par)
	{
		return build(index, base, w, h, 0, 0, pixelSize, p, par);
	}

	/**
	 * Sum of the kernel radii of the incremental blurs from level 0 to the top level: a level's pixel depends
	 * on level-0 pixels at most this far away (in each direction), so a chunk's levels equal the whole
	 * octave's this far inside the chunk's cut edges.
	 */
	static int blurSupport(final SiftParameters p) {
		final double k = Math.pow(2, 1.0 / p.steps);
		int r = 0;
		for (int s = 1; s < p.steps + 3; s++)
			r += GaussianBlur.kernel(p.initialSigma * Math.pow(k, s - 1) * Math.sqrt(k * k - 1)).length - 1;
		return r;
	}

	/**
	 * Builds an octave from a base image that already carries blur initialSigma. The base array becomes
	 * level 0 (it is not copied).
	 *
	 * @param originX where the base's pixel (0, 0) lies in the whole octave (see {@link #originX}; a chunk's)
	 */
	static Octave build(final int index, final float[] base, final int w, final int h, final int originX,
		final int originY, final double pixelSize, final SiftParameters p, final Parallel par)
	{
		final int steps = p.steps;
		final float[][] g = new float[steps + 3][];
		final float[][] d = new float[steps + 2][];
		g[0] = base;
		// Java zeroes new arrays in the allocating thread: allocate the ~2 * steps + 4 images in parallel
		// (serially they cost about a tenth of a strip's time).
		final int levels = 2 * steps + 4;
		final List<float[]> buffers = new ArrayList<>();
		for (final List<float[]> part : par.map(levels, 1, (from, to) -> {
			final List<float[]> out = new ArrayList<>();
			for (int i = from; i < to; i++)
				out.add(new float[w * h]);
			return out;
		}))
			buffers.addAll(part);
		for (int s = 1; s < steps + 3; s++)
			g[s] = buffers.get(s - 1);
		for (int s = 0; s < steps + 2; s++)
			d[s] = buffers.get(steps + 2 + s);
		final float[][] tmp = new float[h][];
		par.forEach(h, 64, (y0, y1) -> {
			for (int y = y0; y < y1; y++)
				tmp[y] = new float[w];
		});
		final double k = Math.pow(2, 1.0 / steps);
		for (int s = 1; s < steps + 3; s++) {
			// Incremental blur: sigma_s^2 = sigma_{s-1}^2 + inc^2.
			final double prev = p.initialSigma * Math.pow(k, s - 1);
			final double inc = prev * Math.sqrt(k * k - 1);
			GaussianBlur.blur(g[s - 1], g[s], tmp, w, h, inc, par);
		}
		for (int s = 0; s < steps + 2; s++) {
			final float[] a = g[s], b = g[s + 1];
			final float[] out = d[s];
			par.forEach(h, 16, (y0, y1) -> {
				for (int i = y0 * w, e = y1 * w; i < e; i++)
					out[i] = b[i] - a[i];
			});
		}
		return new Octave(index, w, h, originX, originY, pixelSize, g, d);
	}

	/** The base of the next octave (every other pixel of level steps), or null below minOctaveSize. */
	float[] nextBase(final int steps, final int minOctaveSize) {
		final int nw = width / 2, nh = height / 2;
		if (Math.min(nw, nh) < minOctaveSize) return null;
		final float[] src = gauss[steps];
		final float[] out = new float[nw * nh];
		for (int y = 0; y < nh; y++) {
			final int s = 2 * y * width, o = y * nw;
			for (int x = 0; x < nw; x++)
				out[o + x] = src[s + 2 * x];
		}
		return out;
	}

	/** Drops the levels no longer needed once extrema are found (keeps levels 1..steps for gradients). */
	void releaseDog() {
		for (int s = 0; s < dog.length; s++)
			dog[s] = null;
	}
}
