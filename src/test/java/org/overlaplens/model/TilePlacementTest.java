package org.overlaplens.model;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class TilePlacementTest {

	@Test
	void linearDerivativeMatchesFiniteDifferences() {
		for (final TilePlacement t : TilePlacement.values()) {
			final double[] q = new double[t.count];
			for (int i = 0; i < q.length; i++) q[i] = 3.0 + 0.7 * i;
			final double r = 500;
			final double[][] da = new double[Math.max(0, t.count - 2)][4];
			t.linearDerivative(q, 0, r, da);
			final double[] a = new double[4], b = new double[4];
			for (int k = 2; k < t.count; k++) {
				final double h = 1e-5;
				q[k] += h;
				t.linear(q, 0, r, a);
				q[k] -= 2 * h;
				t.linear(q, 0, r, b);
				q[k] += h;
				for (int e = 0; e < 4; e++) assertEquals((a[e] - b[e]) / (2 * h), da[k - 2][e], 1e-9, t + " " + k);
			}
		}
	}

	@Test
	void fromOffsetPlacesTheOriginAtTheOffset() {
		for (final TilePlacement t : TilePlacement.values()) {
			final double[] g = new double[2];
			t.apply(t.fromOffset(12.5, -3), 0, 512, 384, 512, 0, 0, g);
			assertEquals(12.5, g[0], 1e-12);
			assertEquals(-3, g[1], 1e-12);
			assertEquals(t, TilePlacement.parse(t.label()));
		}
	}
}
