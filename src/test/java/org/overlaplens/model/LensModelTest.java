package org.overlaplens.model;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;
import org.overlaplens.util.Json;

/** The contract every family meets: Jacobians match finite differences, inverse, JSON round trip. */
class LensModelTest {

	static List<LensModel> families() {
		final SplittableRandom rnd = new SplittableRandom(3);
		final double[] poly = new double[2 * PolynomialModel.termCount(4)];
		for (int i = 0; i < poly.length; i++) poly[i] = 0.004 * (2 * rnd.nextDouble() - 1);
		return Arrays.asList(RadialDivisionModel.division(1024, 768, 4e-8, 540, 360),
			RadialDivisionModel.division(1024, 768, -3e-8, 480, 400),
			RadialDivisionModel.division2(1024, 768, 2e-8, 1e-14, 500, 390),
			new BrownConradyModel(1024, 768, new double[] { 0.01, -0.002, 0.001, -0.0015 }),
			new PolynomialModel(1024, 768, 4, poly));
	}

	@Test
	void parameterJacobianMatchesFiniteDifferences() {
		for (final LensModel m : families()) {
			final int n = m.parameterCount();
			final double[] jx = new double[n], jy = new double[n], a = new double[2], b = new double[2];
			for (final double[] pt : new double[][] { { 10, 20 }, { 1000, 700 }, { 300, 650 } }) {
				m.parameterJacobian(pt[0], pt[1], jx, jy);
				for (int j = 0; j < n; j++) {
					final double h = 1e-6;
					final double[] p = m.parameters();
					p[j] += h;
					m.withParameters(p).apply(pt[0], pt[1], a);
					p[j] -= 2 * h;
					m.withParameters(p).apply(pt[0], pt[1], b);
					final double fx = (a[0] - b[0]) / (2 * h), fy = (a[1] - b[1]) / (2 * h);
					final double tol = 1e-5 * (1 + Math.abs(fx) + Math.abs(fy));
					assertEquals(fx, jx[j], tol, m.type() + " d ux / d " + m.parameterNames()[j]);
					assertEquals(fy, jy[j], tol, m.type() + " d uy / d " + m.parameterNames()[j]);
				}
			}
		}
	}

	@Test
	void pointJacobianMatchesFiniteDifferences() {
		for (final LensModel m : families()) {
			final double[] j = new double[4], a = new double[2], b = new double[2];
			final double h = 1e-4;
			for (final double[] pt : new double[][] { { 5, 7 }, { 900, 100 }, { 512, 384 } }) {
				m.pointJacobian(pt[0], pt[1], j);
				m.apply(pt[0] + h, pt[1], a);
				m.apply(pt[0] - h, pt[1], b);
				assertEquals((a[0] - b[0]) / (2 * h), j[0], 1e-7, m.type());
				assertEquals((a[1] - b[1]) / (2 * h), j[2], 1e-7, m.type());
				m.apply(pt[0], pt[1] + h, a);
				m.apply(pt[0], pt[1] - h, b);
				assertEquals((a[0] - b[0]) / (2 * h), j[1], 1e-7, m.type());
				assertEquals((a[1] - b[1]) / (2 * h), j[3], 1e-7, m.type());
			}
		}
	}

	@Test
	void inverseRoundTripsAtTheTileCorners() {
		for (final LensModel m : families()) {
			final double[] u = new double[2], back = new double[2];
			for (final double[] pt : new double[][] { { 0, 0 }, { 1024, 0 }, { 0, 768 }, { 1024, 768 }, { 512, 384 },
				{ 1024, 384 } })
			{
				m.apply(pt[0], pt[1], u);
				m.inverse(u[0], u[1], back);
				assertEquals(pt[0], back[0], 1e-7, m.type() + " corner " + Arrays.toString(pt));
				assertEquals(pt[1], back[1], 1e-7, m.type() + " corner " + Arrays.toString(pt));
			}
		}
	}

	@Test
	void moderateModelsDoNotFoldAndJsonRoundTrips() throws Exception {
		for (final LensModel m : families()) {
			assertNull(m.foldProblem(), m.type());
			@SuppressWarnings("unchecked")
			final Map<String, Object> parsed = (Map<String, Object>) Json.parse(Json.write(m.toJson()));
			final LensModel back = ModelJson.lensModel(parsed, "result.json");
			assertEquals(m.type(), back.type());
			final double[] a = new double[2], b = new double[2];
			m.apply(17, 700, a);
			back.apply(17, 700, b);
			assertEquals(a[0], b[0], 1e-9);
			assertEquals(a[1], b[1], 1e-9);
			// the PointMap reader accepts every family too
			ModelJson.fromJson(parsed, "result.json").apply(17, 700, b);
			assertEquals(a[0], b[0], 1e-9);
		}
	}

	@Test
	void identityChangesNothing() {
		for (final LensModel m : families()) {
			final double[] u = new double[2];
			m.identity().apply(123.5, 456.25, u);
			assertEquals(123.5, u[0], 1e-12, m.type());
			assertEquals(456.25, u[1], 1e-12, m.type());
			assertTrue(m.identity().foldProblem() == null);
		}
	}

	@Test
	void absurdlyLargeCorrectionsAreRefusedInEveryFamily() {
		// one-to-one, but a 2048 px tile spread over ~100,000 px
		final String p = new BrownConradyModel(2048, 2048, new double[] { 50, 0, 0, 0 }).foldProblem();
		assertTrue(p != null && p.contains("no lens distortion"), p);
		assertTrue(new BrownConradyModel(2048, 2048, new double[] { -3, 0, 0, 0 }).foldProblem().contains("folds"));
		assertNull(new BrownConradyModel(2048, 2048, new double[] { 1e-3, 0, 0, 0 }).foldProblem());
		assertTrue(RadialDivisionModel.division(2048, 2048, 1e-6, 1024, 1024).foldProblem() != null);
	}
}
