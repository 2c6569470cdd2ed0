package org.overlaplens.trakem2;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.model.PointMap;

class NonLinearTransformFitTest {

	/** Max error on a fine grid of its own (401 x 401 plus the exact edges), independent of the fit's. */
	private static double maxError(final PointMap a, final PointMap b, final int w, final int h) {
		final double[] p = new double[2], q = new double[2];
		double max = 0;
		for (int j = 0; j <= 400; j++) for (int i = 0; i <= 400; i++) {
			final double x = (w - 1) * i / 400.0 + (i == 400 ? 1 : 0), y = (h - 1) * j / 400.0 + (j == 400 ? 1 : 0);
			a.apply(x, y, p);
			b.apply(x, y, q);
			max = Math.max(max, Math.hypot(p[0] - q[0], p[1] - q[1]));
		}
		return max;
	}

	@Test
	void reportScaleDivisionModelWithinOneHundredthPixel() {
		final RadialDivisionModel m = RadialDivisionModel.exact(12288, 12288, 2e-11, 6144, 6144);
		final NonLinearTransformFit.Result r = NonLinearTransformFit.fit(m, 12288, 12288, 5);
		final double e = maxError(r.transform, m, 12288, 12288);
		assertTrue(e < 0.01, "max error " + e);
		assertTrue(r.maxErrorPx < 0.01 && Math.abs(r.maxErrorPx - e) < 0.005, "reported " + r.maxErrorPx + " vs " + e);
		// and the correction is real: corners move by ~13 px
		final double[] c = new double[2];
		m.apply(0, 0, c);
		assertTrue(Math.hypot(c[0], c[1]) > 10);
		// survives its own data string
		final NonLinearTransform back = NonLinearTransform.parse(r.transform.format());
		assertEquals(0, maxError(back, r.transform, 12288, 12288), 1e-9);
	}

	@Test
	void errorShrinksWithDegreeAsTheSpecCheckSays() {
		// docs/trakem2.md: 2048 x 1536, K = 2e-8: 0.25 px at d = 3, 2.6e-3 px at d = 5, 2.4e-5 at d = 7
		final RadialDivisionModel m = RadialDivisionModel.exact(2048, 1536, 2e-8, 1024, 768);
		final double e3 = NonLinearTransformFit.fit(m, 2048, 1536, 3).maxErrorPx;
		final double e5 = NonLinearTransformFit.fit(m, 2048, 1536, 5).maxErrorPx;
		final double e7 = NonLinearTransformFit.fit(m, 2048, 1536, 7).maxErrorPx;
		assertTrue(e3 < 0.3 && e3 > 0.01, "d=3: " + e3);
		assertTrue(e5 < 3e-3, "d=5: " + e5);
		assertTrue(e7 < 3e-5, "d=7: " + e7);
	}

	@Test
	void exactPolynomialIsReproduced() {
		// the multiplicative form x_u = c + (x_d - c)(1 + k r^2) is an exact cubic
		final PointMap cubic = (x, y, o) -> {
			final double dx = x - 300, dy = y - 200, s = 1 + 1e-7 * (dx * dx + dy * dy);
			o[0] = 300 + dx * s;
			o[1] = 200 + dy * s;
		};
		final NonLinearTransformFit.Result r = NonLinearTransformFit.fit(cubic, 640, 480, 3);
		assertTrue(r.maxErrorPx < 1e-8, "cubic: " + r.maxErrorPx);
	}
}
