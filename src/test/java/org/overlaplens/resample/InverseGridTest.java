package org.overlaplens.resample;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;
import org.overlaplens.model.RadialDivisionModel;

class InverseGridTest {

	@Test
	void theGridFollowsTheExactInverse() {
		// the report's regime at 12288 px: about 13 px at the corners
		final int w = 12288, h = 12288;
		final RadialDivisionModel m = RadialDivisionModel.division(w, h, 2e-11, 0.52 * w, 0.48 * h);
		final InverseGrid g = new InverseGrid(m::inverse, w, h, 16);
		final double[] a = new double[2], b = new double[2];
		double worst = 0;
		for (int y = 0; y < h; y += 997) for (int x = 0; x < w; x += 1009) {
			g.at(x, y, a);
			m.inverse(x, y, b);
			worst = Math.max(worst, Math.hypot(a[0] - b[0], a[1] - b[1]));
		}
		assertEquals(0, worst, 1e-3, "bilinear inverse over 16 px cells");
	}
}
