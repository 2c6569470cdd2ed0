package org.overlaplens.trakem2;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

class TransformBoundingBoxTest {

	@Test
	void identityOnTheSpecExample() {
		final TransformBoundingBox b = TransformBoundingBox.of((x, y, o) -> {
			o[0] = x;
			o[1] = y;
		}, 2048, 1536, 32);
		assertEquals("(0, 0, 2047, 1535)", b.toString());
	}

	@Test
	void truncatesTowardZeroAndCeilsTheSize() {
		// shifted by (-2.5, 3.7): x = (int) -2.5 = -2 (not floor -3), width = ceil(99 - 0) = 99
		final TransformBoundingBox b = TransformBoundingBox.of((x, y, o) -> {
			o[0] = x - 2.5;
			o[1] = y + 3.7;
		}, 100, 50, 4);
		assertEquals(-2, b.x);
		assertEquals(3, b.y);
		assertEquals(99, b.width);
		assertEquals(49, b.height);
	}

	@Test
	void seesTheHalfRows() {
		// a bump only at the first half-row's vertices (y = dy/2) must widen the box
		final int w = 64, h = 64, m = 2;
		// numXs = 2, dxR = 64, dyR = 2*sqrt(0.75)*64 = 110.9 -> numYs = max(2, (int)(0.577+0.5)+1) = 2
		final double dy = h - 1.0;
		final TransformBoundingBox b = TransformBoundingBox.of((x, y, o) -> {
			o[0] = x;
			o[1] = Math.abs(y - dy / 2) < 1e-9 ? -10 : y;
		}, w, h, m);
		assertEquals(-10, b.y);
	}

	@Test
	void rejectsNonFiniteTransforms() {
		assertThrows(IllegalArgumentException.class, () -> TransformBoundingBox.of((x, y, o) -> {
			o[0] = x == 0 ? Double.NaN : x;
			o[1] = y;
		}, 10, 10, 4));
	}
}
