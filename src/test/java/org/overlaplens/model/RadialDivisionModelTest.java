package org.overlaplens.model;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class RadialDivisionModelTest {

	@Test
	void agreesWithTheReportsEquations() {
		final RadialDivisionModel m = RadialDivisionModel.division(12288, 12288, -2e-11, 6144, 6144);
		final double[] a = new double[2], b = new double[2];
		m.apply(100, 12000, a);
		report(-2e-11, 6144, 6144, 100, 12000, b);
		assertEquals(b[0], a[0], 1e-9);
		assertEquals(b[1], a[1], 1e-9);
		assertEquals(-2e-11, m.reportValues()[0], 1e-24);
		// normalised: k = K R^2, centre offset in half tiles
		assertEquals(-2e-11 * 6144 * 6144, m.parameter(0), 1e-15);
		assertEquals(0, m.parameter(1), 0);
	}

	/** Eq. (1)-(2) as the report writes them: x_u = c + (x_d - c) / (1 + K r^2), r = |x_d - c|. */
	private static void report(final double k, final double xc, final double yc, final double x, final double y,
		final double[] out)
	{
		final double dx = x - xc, dy = y - yc;
		final double s = 1.0 / (1.0 + k * (dx * dx + dy * dy));
		out[0] = xc + dx * s;
		out[1] = yc + dy * s;
	}

	/** exact() computes with K and the centre as given: the report's equations to the last bit. */
	@Test
	void exactKeepsTheReportValuesBitForBit() {
		final double k = 7.3e-10, xc = 1061.3, yc = 987.7;
		final RadialDivisionModel m = RadialDivisionModel.exact(2048, 2048, k, xc, yc);
		assertEquals(k, m.k1(), 0);
		assertEquals(xc, m.xc(), 0);
		assertEquals(yc, m.yc(), 0);
		final double[] a = new double[2], b = new double[2];
		for (final double[] p : new double[][] { { 0, 0 }, { 2047, 3 }, { 17.25, 1900.5 }, { 1024, 1024 } }) {
			m.apply(p[0], p[1], a);
			report(k, xc, yc, p[0], p[1], b);
			assertEquals(b[0], a[0], 0);
			assertEquals(b[1], a[1], 0);
		}
		assertArrayEquals(RadialDivisionModel.division(2048, 2048, k, xc, yc).parameters(), m.parameters(), 0);
	}

	/** Monotone while |K| r^2 < 1 out to the farthest corner of the rectangle, for either sign of K. */
	@Test
	void isMonotoneOverChecksTheFarthestCorner() {
		final double rc = Math.hypot(1023, 1023);
		assertTrue(RadialDivisionModel.exact(2048, 2048, 0.99 / (rc * rc), 0, 0).isMonotoneOver(1023, 1023));
		assertFalse(RadialDivisionModel.exact(2048, 2048, 1.01 / (rc * rc), 0, 0).isMonotoneOver(1023, 1023));
		assertFalse(RadialDivisionModel.exact(2048, 2048, -1.01 / (rc * rc), 0, 0).isMonotoneOver(1023, 1023));
		assertTrue(RadialDivisionModel.exact(2048, 2048, 0, 5, 5).isMonotoneOver(1e9, 1e9));
	}

	@Test
	void foldCheckRefusesKr2OfOneInsideTheTile() {
		// corner radius from the middle of a 2048 tile: 1448 px; K r^2 = 1 there at K = 4.77e-7
		final double rc = Math.hypot(1024, 1024);
		assertNull(RadialDivisionModel.division(2048, 2048, 0.9 / (rc * rc), 1024, 1024).foldProblem());
		final String p = RadialDivisionModel.division(2048, 2048, 1.05 / (rc * rc), 1024, 1024).foldProblem();
		assertNotNull(p);
		assertTrue(p.contains("folds"), p);
		// a pole (1 + K r^2 = 0) inside the tile is refused as well
		assertNotNull(RadialDivisionModel.division(2048, 2048, -1.1 / (rc * rc), 1024, 1024).foldProblem());
		assertNull(RadialDivisionModel.division(2048, 2048, -0.3 / (rc * rc), 1024, 1024).foldProblem());
	}

	@Test
	void inverseAtTheCornersOfAStronglyDistortedTile() {
		final double rc = Math.hypot(1024, 1024);
		for (final double kr2 : new double[] { 0.8, -0.5 }) {
			final RadialDivisionModel m = RadialDivisionModel.division(2048, 2048, kr2 / (rc * rc), 1000, 1030);
			final double[] u = new double[2], back = new double[2];
			for (final double[] c : new double[][] { { 0, 0 }, { 2048, 0 }, { 0, 2048 }, { 2048, 2048 } }) {
				m.apply(c[0], c[1], u);
				m.inverse(u[0], u[1], back);
				assertEquals(c[0], back[0], 1e-6, "K r^2 " + kr2);
				assertEquals(c[1], back[1], 1e-6, "K r^2 " + kr2);
			}
		}
	}
}
