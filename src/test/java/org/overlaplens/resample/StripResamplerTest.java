package org.overlaplens.resample;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;
import org.overlaplens.model.RadialDivisionModel;

class StripResamplerTest {

	/** Resamples a whole w x h image strip by strip, as undistort does. */
	static float[] resample(final float[] raw, final int w, final int h, final InverseGrid g,
		final StripResampler.Interpolation ip, final int stripRows)
	{
		final float[] out = new float[w * h], strip = new float[stripRows * w];
		for (int y0 = 0; y0 < h; y0 += stripRows) {
			final int rows = Math.min(stripRows, h - y0);
			final int[] band = StripResampler.rawRows(g, y0, rows, h);
			final float[] b = new float[(band[1] - band[0]) * w];
			System.arraycopy(raw, band[0] * w, b, 0, b.length);
			StripResampler.resample(g, y0, rows, b, band[0], band[1] - band[0], w, h, ip, -1f, strip);
			System.arraycopy(strip, 0, out, y0 * w, rows * w);
		}
		return out;
	}

	@Test
	void theIdentityCopiesThePixels() {
		final int w = 37, h = 29;
		final float[] raw = new float[w * h];
		for (int i = 0; i < raw.length; i++) raw[i] = (i * 7919) % 251;
		final InverseGrid g = new InverseGrid((x, y, o) -> {
			o[0] = x;
			o[1] = y;
		}, w, h, 8);
		for (final StripResampler.Interpolation ip : StripResampler.Interpolation.values()) {
			final float[] out = resample(raw, w, h, g, ip, 5);
			for (int i = 0; i < raw.length; i++) assertEquals(raw[i], out[i], 1e-4, ip + " pixel " + i);
		}
	}

	@Test
	void bothInterpolationsReproduceALinearRampThroughAStrongDistortion() {
		final int w = 160, h = 120;
		// a linear image v = 3 x + 2 y: both kernels reproduce it exactly, so the output is 3 x_d + 2 y_d
		final float[] raw = new float[w * h];
		for (int y = 0; y < h; y++) for (int x = 0; x < w; x++) raw[y * w + x] = 3 * x + 2 * y;
		final RadialDivisionModel m = RadialDivisionModel.division(w, h, 2e-6, 85, 55);
		final InverseGrid g = new InverseGrid(m::inverse, w, h, 4);
		final double[] d = new double[2];
		for (final StripResampler.Interpolation ip : StripResampler.Interpolation.values()) {
			final float[] out = resample(raw, w, h, g, ip, 7);
			int inside = 0, outside = 0;
			for (int y = 0; y < h; y++) for (int x = 0; x < w; x++) {
				m.inverse(x, y, d);
				final float v = out[y * w + x];
				if (d[0] >= 1 && d[0] <= w - 2 && d[1] >= 1 && d[1] <= h - 2) {
					assertEquals(3 * d[0] + 2 * d[1], v, 0.02, ip + " at " + x + "," + y);
					inside++;
				}
				else if (d[0] < -0.6 || d[0] > w - 0.4 || d[1] < -0.6 || d[1] > h - 0.4) {
					assertEquals(-1f, v, ip + ": no raw pixel at " + x + "," + y + " gets the fill value");
					outside++;
				}
			}
			assertEquals(true, inside > 0.8 * w * h && outside > 0, inside + " inside, " + outside + " outside");
		}
	}
}
