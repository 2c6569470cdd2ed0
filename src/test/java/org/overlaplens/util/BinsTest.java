package org.overlaplens.util;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

class BinsTest {

	@Test
	void everyBoundAndAHairBelowItAreInTheRightBin() {
		for (final double extent : new double[] { 1200, 1000, 0.3, 7, 1e-300, 12288 * 1.1 })
			for (int count = 1; count <= 9; count++) {
				for (int k = 0; k < count; k++) {
					final double lo = Bins.lower(k, extent, count);
					assertEquals(k, Bins.index(lo, extent, count), "on bound " + k + " of " + count + " over " + extent);
					if (k > 0)
						assertEquals(k - 1, Bins.index(Math.nextDown(lo), extent, count), "below bound " + k + " of " + count);
				}
				assertEquals(count - 1, Bins.index(Math.nextDown(extent), extent, count), "nextDown(extent)");
				assertEquals(-1, Bins.index(extent, extent, count), "extent itself");
			}
	}

	@Test
	void zeroesNonFiniteAndOutsideValues() {
		assertEquals(0, Bins.index(-0.0, 1200, 4));
		assertEquals(0, Bins.index(0.0, 1200, 4));
		assertEquals(-1, Bins.index(-Double.MIN_VALUE, 1200, 4));
		assertEquals(-1, Bins.index(Double.NaN, 1200, 4));
		assertEquals(-1, Bins.index(Double.POSITIVE_INFINITY, 1200, 4));
		assertEquals(-1, Bins.index(Double.NEGATIVE_INFINITY, 1200, 4));
		assertEquals(-1, Bins.index(5, Double.NaN, 4));
		assertEquals(-1, Bins.index(5, 0, 4));
		assertEquals(-1, Bins.index(5, 1200, 0));
		assertEquals(0, Bins.index(5, Double.POSITIVE_INFINITY, 4));
	}

	@Test
	void randomValuesLieBetweenTheirBinsBounds() {
		final SplittableRandom rnd = new SplittableRandom(3);
		for (int t = 0; t < 100000; t++) {
			final double extent = Math.exp(rnd.nextDouble(-5, 12));
			final int count = rnd.nextInt(1, 50);
			final double v = rnd.nextDouble() * extent;
			final int k = Bins.index(v, extent, count);
			assertTrue(k >= 0 && k < count && Bins.lower(k, extent, count) <= v && v < Bins.lower(k + 1, extent, count),
				v + " in bin " + k + " of " + count + " over " + extent);
		}
	}
}
