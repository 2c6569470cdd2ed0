package org.overlaplens.synth;

import org.overlaplens.model.FieldError;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.overlaplens.model.PointMap;

class CalibrationFieldTest {

	/** A frame-pixel calibration: an affine (as render's are, far from the identity) plus a cubic bulge. */
	static PointMap calibration(final double bulge) {
		return (x, y, out) -> {
			final double u = (x - 1280) / 1280, v = (y - 1080) / 1080;
			out[0] = 0.99 * x + 0.05 * y + 130 + bulge * u * (u * u + v * v);
			out[1] = -0.05 * x + 1.01 * y + 30 + bulge * v * (u * u + v * v);
		};
	}

	@Test
	void binsA2560x2160FrameInto1280x1080TilesAndCropsSquareOnes() {
		final CalibrationField binned = new CalibrationField(calibration(8), 2560, 2160, 1280, 1080);
		assertEquals(2, binned.scale);
		assertEquals(0, binned.offsetX);
		assertEquals(0, binned.offsetY);
		final CalibrationField square = new CalibrationField(calibration(8), 2560, 2160, 1080, 1080);
		assertEquals(2, square.scale);
		assertEquals(200, square.offsetX);
		assertEquals(0, square.offsetY);
	}

	@Test
	void anAffineCalibrationIsNoDistortionAndTheFieldHasNoAffineLeft() {
		final CalibrationField flat = new CalibrationField(calibration(0), 2560, 2160, 1280, 1080);
		final double[] out = new double[2];
		for (final double[] p : FieldError.grid(1280, 1080, 7)) {
			flat.apply(p[0], p[1], out);
			assertEquals(p[0], out[0], 1e-9);
			assertEquals(p[1], out[1], 1e-9);
		}
		assertEquals(0, flat.uncorrected().rms, 1e-9);

		final CalibrationField f = new CalibrationField(calibration(8), 2560, 2160, 1280, 1080);
		final double[][] p = FieldError.grid(1280, 1080, FieldError.GRID), v = new double[p.length][2];
		for (int i = 0; i < p.length; i++) f.apply(p[i][0], p[i][1], v[i]);
		final double[][] a = FieldError.affineFit(p, v);
		final double[] identity = { 1, 0, 0, 0, 1, 0 };
		for (int k = 0; k < 6; k++) assertEquals(identity[k], a[k / 3][k % 3], 1e-9);
		// the removed affine is the calibration's, in tile pixels (translation scaled by 1/2)
		final double[][] removed = f.removedAffine();
		assertEquals(0.99, removed[0][0], 0.01);
		assertEquals(1.01, removed[1][1], 0.01);
	}

	@Test
	void theFieldIsTheCalibrationsNonAffinePartInTilePixels() {
		// binned 2 x 2, a bulge of 8 frame px is 4 tile px: the field's size halves, and it is linear in the bulge
		final double rms8 = new CalibrationField(calibration(8), 2560, 2160, 1280, 1080).uncorrected().rms;
		final double rms16 = new CalibrationField(calibration(16), 2560, 2160, 1280, 1080).uncorrected().rms;
		final double frame = new CalibrationField(calibration(8), 2560, 2160, 2560, 2160).uncorrected().rms;
		assertTrue(rms8 > 0.1, "a cubic bulge is not affine: " + rms8);
		assertEquals(2 * rms8, rms16, 1e-9);
		// (the frame's grid spans 0..2559, the binned tile's 0..2558 in frame px: equal to a few parts in a thousand)
		assertEquals(frame / 2, rms8, 5e-3 * rms8);
		// and the rms over the grid of |x_u - x| is the same number: nothing affine is left to take out
		final CalibrationField f = new CalibrationField(calibration(8), 2560, 2160, 1280, 1080);
		double s = 0;
		final double[][] p = FieldError.grid(1280, 1080, FieldError.GRID);
		final double[] out = new double[2];
		for (final double[] q : p) {
			f.apply(q[0], q[1], out);
			s += (out[0] - q[0]) * (out[0] - q[0]) + (out[1] - q[1]) * (out[1] - q[1]);
		}
		assertEquals(Math.sqrt(s / p.length), rms8, 1e-9);
	}
}
