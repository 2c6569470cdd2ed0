package org.overlaplens.sift;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;

import org.junit.jupiter.api.Test;

class OrientationHistogramTest {

	private static final float PI_F = (float) Math.PI;

	/** A uniform field: every pixel magnitude 1 at this direction. */
	private static GradientField uniform(final float angle) {
		final int w = 40, h = 40;
		final float[] mag = new float[w * h], ang = new float[w * h];
		Arrays.fill(mag, 1);
		Arrays.fill(ang, angle);
		return new GradientField(w, h, mag, ang);
	}

	private static double only(final float angle) {
		final double[] out = new double[OrientationHistogram.BINS];
		final int n = new OrientationHistogram().assign(uniform(angle), new Keypoint(20, 20, 1, 20, 20, 2), out);
		assertEquals(1, n, "one peak for direction " + angle);
		assertTrue(out[0] >= -Math.PI && out[0] < Math.PI, "orientation " + out[0]);
		return out[0];
	}

	@Test
	void directionsOnTheWrapPointsGiveOneOrientationInTheHalfOpenTurn() {
		// (float) pi is above pi: pi_f * 36 / 2pi rounds to bin 18 from either side, the orientation is -pi
		assertEquals(-Math.PI, only(PI_F), 1e-6);
		assertEquals(-Math.PI, only(-PI_F), 1e-6);
		assertEquals(-Math.PI, only(Math.nextDown(PI_F)), 1e-6);
		assertEquals(0, only(-0f), 1e-12);
		assertEquals(0, only(0f), 1e-12);
		// half a bin: rounds to the upper bin (Math.round), so 5 degrees lands on 10
		final float halfBin = (float) (Math.PI / 36);
		assertEquals(2 * Math.PI / 36, only(Math.nextUp(halfBin)), 1e-6);
		assertEquals(0, only(Math.nextDown(halfBin)), 1e-6);
	}

	@Test
	void aFlatFieldHasNoOrientation() {
		final GradientField g = new GradientField(40, 40, new float[1600], new float[1600]);
		assertEquals(0, new OrientationHistogram().assign(g, new Keypoint(20, 20, 1, 20, 20, 2), new double[36]));
	}
}
