package org.overlaplens.synth;

import java.util.SplittableRandom;

/**
 * Integer hashing and smooth value noise on a lattice, the building blocks of {@link Specimen}.
 * Value noise reads a precomputed periodic table (1024 x 1024 lattice points, one or more independent
 * channels per point) rather than hashing each lattice corner, so one sample of all channels costs one
 * floor, one set of weights and 4 loads per channel. The period (1024 lattice steps) is far above any
 * tile overlap; {@code salt} shifts the table so that different uses are independent.
 */
final class LatticeNoise {

	static final int BITS = 10;
	static final int SIZE = 1 << BITS;
	static final int MASK = SIZE - 1;

	private final int channels;
	private final float[] table;

	LatticeNoise(final long seed, final int channels) {
		this.channels = channels;
		this.table = new float[SIZE * SIZE * channels];
		final SplittableRandom random = new SplittableRandom(seed);
		for (int i = 0; i < table.length; i++) table[i] = (float) (2 * random.nextDouble() - 1);
	}

	/**
	 * A single-channel table whose entry (i, j) is {@code sum_k amplitude[k] * source.value(i / spacing[k],
	 * j / spacing[k], salt k)}: several fine octaves baked into one table, read at lattice spacing 1 px
	 * with {@link #linear}, so one lookup replaces one per octave (the baked layer repeats every 1024 px).
	 */
	static LatticeNoise baked(final LatticeNoise source, final double[] spacing, final double[] amplitude) {
		final LatticeNoise b = new LatticeNoise(1);
		for (int j = 0; j < SIZE; j++) for (int i = 0; i < SIZE; i++) {
			double v = 0;
			for (int k = 0; k < spacing.length; k++) {
				// wrap each octave onto the table period so the baked table is seamless
				final double period = SIZE / spacing[k];
				v += amplitude[k] * source.periodicValue(i / spacing[k], j / spacing[k], k + 5, period);
			}
			b.table[(j << BITS) | i] = (float) v;
		}
		return b;
	}

	private LatticeNoise(final int channels) {
		this.channels = channels;
		this.table = new float[SIZE * SIZE * channels];
	}

	/** value() with lattice indices wrapped at a period (rounded to whole lattice steps). */
	private double periodicValue(final double x, final double y, final int salt, final double period) {
		final int p = Math.max(1, (int) Math.round(period));
		final double fx = Math.floor(x), fy = Math.floor(y);
		double tx = x - fx, ty = y - fy;
		tx = tx * tx * (3 - 2 * tx);
		ty = ty * ty * (3 - 2 * ty);
		final int ix = (int) fx, iy = (int) fy;
		final int x0 = Math.floorMod(ix, p) + salt * 337, x1 = Math.floorMod(ix + 1, p) + salt * 337;
		final int y0 = Math.floorMod(iy, p) + salt * 719, y1 = Math.floorMod(iy + 1, p) + salt * 719;
		final double a = at(x0, y0), b = at(x1, y0), c = at(x0, y1), d = at(x1, y1);
		final double top = a + (b - a) * tx;
		final double bottom = c + (d - c) * tx;
		return top + (bottom - top) * ty;
	}

	private double at(final int ix, final int iy) {
		return table[(((iy & MASK) << BITS) | (ix & MASK)) * channels];
	}

	/** Plain bilinear interpolation of channel 0 at lattice spacing 1 (for baked tables). */
	double linear(final double x, final double y) {
		final double fx = Math.floor(x), fy = Math.floor(y);
		final int ix = (int) fx, iy = (int) fy;
		final double tx = x - fx, ty = y - fy;
		final int x0 = ix & MASK, x1 = (ix + 1) & MASK;
		final int r0 = (iy & MASK) << BITS, r1 = ((iy + 1) & MASK) << BITS;
		final double a = table[r0 | x0], b = table[r0 | x1];
		final double c = table[r1 | x0], d = table[r1 | x1];
		final double top = a + (b - a) * tx;
		final double bottom = c + (d - c) * tx;
		return top + (bottom - top) * ty;
	}

	int channels() {
		return channels;
	}

	/** Smooth (C1, smoothstep-weighted) value noise in [-1, 1] at lattice spacing 1, channel 0. */
	double value(final double x, final double y, final int salt) {
		final double fx = Math.floor(x), fy = Math.floor(y);
		final int ix = (int) fx + salt * 337, iy = (int) fy + salt * 719;
		double tx = x - fx, ty = y - fy;
		tx = tx * tx * (3 - 2 * tx);
		ty = ty * ty * (3 - 2 * ty);
		final int c = channels;
		final int x0 = (ix & MASK) * c, x1 = ((ix + 1) & MASK) * c;
		final int r0 = ((iy & MASK) << BITS) * c, r1 = (((iy + 1) & MASK) << BITS) * c;
		final double a = table[r0 + x0], b = table[r0 + x1];
		final double cc = table[r1 + x0], d = table[r1 + x1];
		final double top = a + (b - a) * tx;
		final double bottom = cc + (d - cc) * tx;
		return top + (bottom - top) * ty;
	}

	/**
	 * One thread's place in a multi-channel table: the corner values of the lattice cell it read last,
	 * so that the many consecutive samples inside one cell of a coarse noise skip the table.
	 */
	final class Cursor {
		private int cx = Integer.MIN_VALUE, cy = Integer.MIN_VALUE;
		private final double[] corners = new double[4 * channels];

		/** All channels of the noise at (x, y) (salt 0) into out[0 .. channels-1]. */
		void values(final double x, final double y, final double[] out) {
			final double fx = Math.floor(x), fy = Math.floor(y);
			final int ix = (int) fx, iy = (int) fy;
			final int c = channels;
			final double[] k4 = corners;
			if (ix != cx || iy != cy) {
				cx = ix;
				cy = iy;
				final int x0 = (ix & MASK) * c, x1 = ((ix + 1) & MASK) * c;
				final int r0 = ((iy & MASK) << BITS) * c, r1 = (((iy + 1) & MASK) << BITS) * c;
				for (int k = 0; k < c; k++) {
					k4[4 * k] = table[r0 + x0 + k];
					k4[4 * k + 1] = table[r0 + x1 + k];
					k4[4 * k + 2] = table[r1 + x0 + k];
					k4[4 * k + 3] = table[r1 + x1 + k];
				}
			}
			double tx = x - fx, ty = y - fy;
			tx = tx * tx * (3 - 2 * tx);
			ty = ty * ty * (3 - 2 * ty);
			for (int k = 0; k < c; k++) {
				final double a = k4[4 * k], b = k4[4 * k + 1], cc = k4[4 * k + 2], d = k4[4 * k + 3];
				final double top = a + (b - a) * tx;
				final double bottom = cc + (d - cc) * tx;
				out[k] = top + (bottom - top) * ty;
			}
		}
	}

	/** SplitMix64's finaliser: a well-mixed 64-bit hash. */
	static long mix(long z) {
		z = (z ^ (z >>> 30)) * 0xbf58476d1ce4e5b9L;
		z = (z ^ (z >>> 27)) * 0x94d049bb133111ebL;
		return z ^ (z >>> 31);
	}

	/** Hash of an integer lattice cell and a salt (which object layer asks). */
	static long cell(final int ix, final int iy, final long salt) {
		return mix(ix * 0x9E3779B97F4A7C15L + iy * 0xC2B2AE3D27D4EB4FL + salt);
	}

	/** Bits [shift, shift+16) of a hash as a uniform number in [0, 1). */
	static double unit(final long hash, final int shift) {
		return ((hash >>> shift) & 0xFFFF) * (1.0 / 65536);
	}
}
