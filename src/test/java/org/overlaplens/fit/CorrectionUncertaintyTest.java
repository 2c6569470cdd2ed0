package org.overlaplens.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.LensModel;
import org.overlaplens.model.RadialDivisionModel;

class CorrectionUncertaintyTest {

	static final int W = 1024;

	/** The division fit's correction error over the tile modulo affine, against the standard error it reports. */
	private static double[] errorAndReported(final SyntheticMatches s, final double density, final long seed) {
		return errorAndReported(s, density, seed, ModelChoice.DIVISION, 5);
	}

	/** {error modulo affine against the truth, reported rms, reported max} of one fit (px). */
	private static double[] errorAndReported(final SyntheticMatches s, final double density, final long seed,
		final ModelChoice family, final int degree)
	{
		final RadialDivisionModel truth = RadialDivisionModel.division(W, W, 1.2e-8, 530, 495);
		final List<PointMatch> m = s.matches(truth, density, 0.3, 0.03, seed);
		final Map<String, double[]> xml = s.perturbedOffsets(3, seed + 1000);
		final FitOptions o = FitOptions.reportMethod();
		o.model = family;
		o.degree = degree;
		o.folds = 0; // no held-out residual: not what this measures, and 6x the time
		final LensFit f = LensEstimator.estimate(m, s.sizes, xml, s.ids.get(0), o);
		return new double[] { CorrectionUncertainty.affineFreeRms(f.model, truth), f.correctionUncertainty.rms,
			f.correctionUncertainty.max };
	}

	@Test
	void theTrueErrorOverTheTileIsWithinThreeReportedStandardErrors() {
		// the report's 2x2 geometry (20 seeds) and a 3x3 grid with 20% overlap (10), 3% gross outliers (Huber
		// weights and rejection at work); the family (division) can represent the true field
		for (final SyntheticMatches s : Arrays.asList(SyntheticMatches.report(W), SyntheticMatches.grid(W, 3, 3, 0.2))) {
			final int seeds = s.ids.size() == 4 ? 20 : 10;
			final double[] ratio = new double[seeds];
			int within = 0;
			for (int i = 0; i < seeds; i++) {
				final double[] e = errorAndReported(s, 3000, 100 + 7 * i);
				ratio[i] = e[0] / e[1];
				assertTrue(e[2] >= e[1], "max " + e[2] + " below rms " + e[1]);
				if (ratio[i] <= 3) within++;
			}
			final double[] sorted = ratio.clone();
			Arrays.sort(sorted);
			System.out.printf("CorrectionUncertainty %d tiles: true / reported rms over %d seeds: median %.2f, " +
				"min %.2f, max %.2f, mean square %.2f%n", s.ids.size(), seeds, sorted[seeds / 2], sorted[0],
				sorted[seeds - 1], meanSquare(ratio));
			assertTrue(within >= 0.9 * seeds, within + " of " + seeds + " within 3x: " + Arrays.toString(ratio));
			// not honest by being useless: the reported error is of the size of the true one
			assertTrue(sorted[seeds / 2] > 0.3, "reported rms far too pessimistic: " + Arrays.toString(ratio));
		}
	}

	@Test
	void theReportedErrorShrinksAsMatchesGrow() {
		final SyntheticMatches s = SyntheticMatches.report(W);
		final double few = errorAndReported(s, 750, 5)[1], many = errorAndReported(s, 3000, 5)[1];
		System.out.printf("CorrectionUncertainty: reported rms %.4f px at 750 matches/Mpx^2, %.4f px at 3000%n", few,
			many);
		// four times the matches: half the standard error
		assertEquals(0.5, many / few, 0.1, few + " -> " + many);
	}

	@Test
	void aPolynomialThatTheOverlapsCannotPinReportsItsLargeErrorHonestly() {
		// issue 15: on the report's 2x2 geometry a degree-5 polynomial fits the overlaps as well as division does,
		// but its interior is unobserved; the uncertainty over the whole tile says so, and is still honest
		final SyntheticMatches s = SyntheticMatches.report(W);
		final StringBuilder figures = new StringBuilder();
		for (int i = 0; i < 3; i++) {
			final double[] poly = errorAndReported(s, 3000, 100 + 7 * i, ModelChoice.POLYNOMIAL, 5);
			final double[] div = errorAndReported(s, 3000, 100 + 7 * i);
			figures.append(String.format(" %.3f/%.3f (division %.3f/%.3f)", poly[0], poly[1], div[0], div[1]));
			assertTrue(poly[0] <= 3 * poly[1], "error / reported: " + figures);
			assertTrue(poly[1] > 20 * div[1], "error / reported: " + figures);
		}
		System.out.println("CorrectionUncertainty polynomial d=5, 2x2, error / reported rms (px):" + figures);
	}

	@Test
	void anAffineUncertaintyIsNone() {
		// a correction whose parameters are an affine of the tile: all of its uncertainty is projected out
		final LensModel affine = new AffineCorrection(new double[6]);
		final double[][] c = new double[6][6];
		for (int i = 0; i < 6; i++) c[i][i] = 1;
		final CorrectionUncertainty u = CorrectionUncertainty.of(affine, c, 4);
		assertEquals(0, u.max, 1e-9);
		assertEquals(CorrectionUncertainty.GRID, u.nx);
		assertEquals(0, CorrectionUncertainty.affineFreeRms(new AffineCorrection(new double[] { 1, 2, .1, .2, .3, .4 }),
			affine), 1e-9);
	}

	/** The report's uncertainty map: one value per grid point whose rms and max are the summary's. */
	@Test
	void perPointValuesAreWhatTheSummaryIsOf() {
		final RadialDivisionModel m = RadialDivisionModel.division(W, W, 1.2e-8, 530, 495);
		final int p = m.parameterCount();
		final double[][] c = new double[p][p];
		for (int i = 0; i < p; i++) c[i][i] = 1e-4 * (i + 1);
		final CorrectionUncertainty u = CorrectionUncertainty.of(m, c, 0.09);
		final double[] each = u.perPoint();
		assertEquals(u.nx * u.ny, each.length);
		double ss = 0, max = 0;
		for (final double e : each) {
			ss += e * e;
			max = Math.max(max, e);
		}
		assertTrue(u.max > 0);
		assertEquals(u.max, max, 1e-12 * u.max);
		assertEquals(u.rms, Math.sqrt(ss / each.length), 1e-12 * u.rms);
		each[0] = -1;
		assertTrue(u.perPoint()[0] >= 0, "a copy");
	}

	@Test
	void theCorrectionsSizeIsItsDistanceFromNoneModuloAffine() {
		final RadialDivisionModel m = RadialDivisionModel.division(W, W, 1.2e-8, 530, 495);
		final double[] size = CorrectionUncertainty.affineFreeSize(m);
		assertEquals(CorrectionUncertainty.affineFreeRms(m, RadialDivisionModel.division(W, W, 0, 530, 495)), size[0],
			1e-9);
		assertTrue(size[1] > size[0] && size[0] > 0.5, Arrays.toString(size));
		// an affine is no correction at all
		assertEquals(0, CorrectionUncertainty.affineFreeSize(new AffineCorrection(new double[] { 1, 2, .1, .2, .3, .4 }))[1],
			1e-9);
	}

	@Test
	void theLinearisedErrorMatchesSampledCorrections() {
		// parameters drawn from a covariance: the rms over draws of the true affine-free distance agrees with the
		// propagated one (which uses the analytic parameter Jacobian, the draws only apply the model)
		final RadialDivisionModel m = RadialDivisionModel.division(W, W, 1.2e-8, 530, 495);
		final double[] sd = { 2e-3, 5e-3, 8e-3 };
		final double[][] c = new double[3][3];
		for (int i = 0; i < 3; i++) c[i][i] = sd[i] * sd[i];
		c[0][1] = c[1][0] = 0.5 * sd[0] * sd[1];
		final CorrectionUncertainty u = CorrectionUncertainty.of(m, c, 1);
		final SplittableRandom rnd = new SplittableRandom(3);
		double s = 0;
		final int draws = 400;
		for (int d = 0; d < draws; d++) {
			final double z0 = SyntheticMatches.gauss(rnd), z1 = SyntheticMatches.gauss(rnd), z2 = SyntheticMatches.gauss(rnd);
			final double[] p = m.parameters();
			p[0] += sd[0] * z0;
			p[1] += sd[1] * (0.5 * z0 + Math.sqrt(0.75) * z1);
			p[2] += sd[2] * z2;
			final double e = CorrectionUncertainty.affineFreeRms(m.withParameters(p), m);
			s += e * e;
		}
		assertEquals(u.rms, Math.sqrt(s / draws), 0.1 * u.rms);
		assertTrue(u.rms > 0.01, "a visible uncertainty: " + u.rms);
	}

	private static double meanSquare(final double[] v) {
		double s = 0;
		for (final double x : v) s += x * x;
		return s / v.length;
	}

	/** u = x + A (x - m) + t: a model that is nothing but an affine. */
	private static final class AffineCorrection extends LensModel {

		AffineCorrection(final double[] p) {
			super(W, 768, p);
		}

		@Override
		public String type() {
			return "affine";
		}

		@Override
		public String[] parameterNames() {
			return new String[] { "tx", "ty", "a", "b", "c", "d" };
		}

		@Override
		public LensModel withParameters(final double[] q) {
			return new AffineCorrection(q);
		}

		@Override
		public void apply(final double x, final double y, final double[] out) {
			out[0] = x + p[0] + p[2] * nx(x) + p[3] * ny(y);
			out[1] = y + p[1] + p[4] * nx(x) + p[5] * ny(y);
		}

		@Override
		public void parameterJacobian(final double x, final double y, final double[] dx, final double[] dy) {
			Arrays.fill(dx, 0);
			Arrays.fill(dy, 0);
			dx[0] = 1;
			dy[1] = 1;
			dx[2] = nx(x);
			dx[3] = ny(y);
			dy[4] = nx(x);
			dy[5] = ny(y);
		}

		@Override
		public void pointJacobian(final double x, final double y, final double[] j) {
			j[0] = 1 + p[2] / radius;
			j[1] = p[3] / radius;
			j[2] = p[4] / radius;
			j[3] = 1 + p[5] / radius;
		}

		@Override
		public Map<String, Object> toJson() {
			return new java.util.LinkedHashMap<>();
		}
	}
}
