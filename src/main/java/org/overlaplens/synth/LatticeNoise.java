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

	/** All channels of the noise at (x, y) into out[0 .. channels-1]. */
	void values(final double x, final double y, final int salt, final double[] out) {
		final double fx = Math.floor(x), fy = Math.floor(y);
		final int ix = (int) fx + salt * 337, iy = (int) fy + salt * 719;
		double tx = x - fx, ty = y - fy;
		tx = tx * tx * (3 - 2 * tx);
		ty = ty * ty * (3 - 2 * ty);
		final int c = channels;
		final int x0 = (ix & MASK) * c, x1 = ((ix + 1) & MASK) * c;
		final int r0 = ((iy & MASK) << BITS) * c, r1 = (((iy + 1) & MASK) << BITS) * c;
		for (int k = 0; k < c; k++) {
			final double a = table[r0 + x0 + k], b = table[r0 + x1 + k];
			final double cc = table[r1 + x0 + k], d = table[r1 + x1 + k];
			final double top = a + (b - a) * tx;
			final double bottom = cc + (d - cc) * tx;
			out[k] = top + (bottom - top) * ty;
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
