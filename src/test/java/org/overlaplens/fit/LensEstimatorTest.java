package org.overlaplens.fit;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.overlaplens.OverlapLensException;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.LensModel;
import org.overlaplens.model.PolynomialModel;
import org.overlaplens.model.RadialDivisionModel;

class LensEstimatorTest {

	static final int W = 2048;

	@Test
	void defaultObjectiveRecoversTheDivisionModelAndOffsets() {
		final SyntheticMatches s = SyntheticMatches.report(W);
		final double k = 3e-9, xc = 1060, yc = 990;
		final RadialDivisionModel truth = RadialDivisionModel.division(W, W, k, xc, yc);
		final List<PointMatch> m = s.matches(truth, 2000, 0.3, 0.03, 11);
		final Map<String, double[]> xml = s.perturbedOffsets(4, 12);
		final LensFit f = LensEstimator.estimate(m, s.sizes, xml, "T0", FitOptions.reportMethod());
		assertEquals("division", f.model.type());
		assertEquals(k, f.modelValues[0], 0.01 * k, "K");
		assertEquals(xc, f.modelValues[1], 0.005 * W, "xc");
		assertEquals(yc, f.modelValues[2], 0.005 * W, "yc");
		for (final String id : s.ids) {
			assertEquals(s.offsets.get(id)[0], f.offsets.get(id)[0], 0.3, id + " x");
			assertEquals(s.offsets.get(id)[1], f.offsets.get(id)[1], 0.3, id + " y");
		}
		// about 3% gross outliers, a few of them too small (5 px) to be told from good matches
		assertTrue(f.inliers < f.total && f.inliers > 0.95 * f.total, f.inliers + " of " + f.total);
		// residuals: 0.3 px noise in both points -> ~0.6 px per match after, well below before
		assertTrue(f.after.rms < 0.7 && f.before.rms > 3, f.before + " / " + f.after);
		assertTrue(f.heldout.rms < 0.7, f.heldout.toString());
		// the standard error is honest: the truth lies within 4 standard errors
		assertEquals(k, f.modelValues[0], 4 * f.modelStandardErrors[0]);
		assertTrue(f.warnings.isEmpty(), f.warnings.toString());
	}

	@Test
	void montagesThatNoMatchLinksShareOneModelWithAFixedTileEach() {
		// two layers of one camera: the same montage twice, matches of the second with their own tile ids
		final SyntheticMatches s = SyntheticMatches.report(W);
		final double k = 3e-9;
		final RadialDivisionModel truth = RadialDivisionModel.division(W, W, k, 1060, 990);
		final List<PointMatch> m = new java.util.ArrayList<>(s.matches(truth, 1000, 0.3, 0.0, 11));
		final Map<String, int[]> sizes = new java.util.LinkedHashMap<>(s.sizes);
		final Map<String, double[]> xml = new java.util.LinkedHashMap<>(s.perturbedOffsets(4, 12));
		for (final PointMatch p : s.matches(truth, 1000, 0.3, 0.0, 13))
			m.add(new PointMatch("1/" + p.tileA, p.xa, p.ya, "1/" + p.tileB, p.xb, p.yb));
		for (final Map.Entry<String, double[]> e : s.perturbedOffsets(4, 14).entrySet()) {
			xml.put("1/" + e.getKey(), e.getValue());
			sizes.put("1/" + e.getKey(), s.sizes.get(e.getKey()));
		}
		// one fixed tile cannot place the other layer's tiles ...
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> LensEstimator.estimate(m, sizes,
			xml, "T0", FitOptions.reportMethod()));
		assertTrue(e.getMessage().contains("too few matches to place tile '1/"), e.getMessage());
		// ... one per layer can, and both layers' matches pin the one model
		final LensFit f = LensEstimator.estimate(m, sizes, xml, "T0", java.util.Collections.singletonList("1/T0"),
			FitOptions.reportMethod());
		assertEquals(k, f.modelValues[0], 4 * f.modelStandardErrors[0], "K");
		assertEquals(k, f.modelValues[0], 0.02 * k, "K");
		assertEquals(xml.get("1/T0")[0], f.offsets.get("1/T0")[0], 1e-9, "the second fixed tile stays");
		for (final String id : s.ids) {
			assertEquals(s.offsets.get(id)[0], f.offsets.get(id)[0], 0.3, id + " x");
			assertEquals(s.offsets.get(id)[0] + xml.get("1/T0")[0] - s.offsets.get(s.ids.get(0))[0], f.offsets.get("1/" +
				id)[0], 0.3, "1/" + id + " x");
		}
		final LensFit one = LensEstimator.estimate(m.subList(0, s.matches(truth, 1000, 0.3, 0.0, 11).size()), s.sizes,
			s.perturbedOffsets(4, 12), "T0", FitOptions.reportMethod());
		assertTrue(f.modelStandardErrors[0] < 0.8 * one.modelStandardErrors[0], f.modelStandardErrors[0] + " vs " +
			one.modelStandardErrors[0]);
	}

	static PolynomialModel nonRadialTruth(final int w) {
		final PolynomialModel id = PolynomialModel.identity(w, w, 3);
		final double[] p = new double[id.parameterCount()];
		final String[] names = id.parameterNames();
		final Object[][] set = { { "a_2_0", 0.003 }, { "a_1_1", -0.002 }, { "b_0_2", 0.004 }, { "b_1_1", 0.002 },
			{ "a_3_0", 0.004 }, { "a_1_2", -0.003 }, { "b_0_3", -0.003 }, { "b_2_1", 0.005 } };
		for (final Object[] e : set) for (int i = 0; i < names.length; i++) if (names[i].equals(e[0]))
			p[i] = (Double) e[1];
		return (PolynomialModel) id.withParameters(p);
	}

	@Test
	void polynomialRecoversANonRadialDistortionAndAutoPicksIt() {
		final int w = 1024;
		final SyntheticMatches s = SyntheticMatches.grid(w, 3, 3, 0.25);
		final PolynomialModel truth = nonRadialTruth(w);
		final List<PointMatch> m = s.matches(truth, 600, 0.3, 0.02, 21);
		final Map<String, double[]> xml = s.perturbedOffsets(3, 22);
		final FitOptions o = FitOptions.reportMethod();
		o.degree = 3;
		o.model = ModelChoice.AUTO;
		o.folds = 3;
		final LensFit f = LensEstimator.estimate(m, s.sizes, xml, s.ids.get(0), o);
		assertEquals("polynomial", f.model.type(), "auto's choice");
		double division = Double.NaN;
		for (final LensFit.Candidate c : f.candidates) if (c.type.equals("division")) division = c.heldoutRms;
		assertTrue(f.heldout.rms < 0.7, "polynomial held-out " + f.heldout);
		assertTrue(division > 1.5 * f.heldout.rms, "division held-out " + division + " vs " + f.heldout.rms);
		// the correction itself is recovered where the data are (the overlaps)
		final double[] a = new double[2], b = new double[2];
		double worst = 0;
		for (final PointMatch pm : m) {
			truth.apply(pm.xa, pm.ya, a);
			f.model.apply(pm.xa, pm.ya, b);
			worst = Math.max(worst, Math.hypot(a[0] - b[0], a[1] - b[1]));
		}
		assertTrue(worst < 0.5, "largest correction error in the overlaps " + worst);
	}

	@Test
	void similarityTilePlacementStillRecoversTheModel() {
		final SyntheticMatches s = SyntheticMatches.report(W);
		final RadialDivisionModel truth = RadialDivisionModel.division(W, W, 3e-9, 1030, 1010);
		final List<PointMatch> m = s.matches(truth, 1500, 0.3, 0.02, 31);
		final FitOptions o = FitOptions.reportMethod();
		o.tileModel = org.overlaplens.model.TilePlacement.SIMILARITY;
		o.folds = 0;
		final LensFit f = LensEstimator.estimate(m, s.sizes, s.perturbedOffsets(3, 32), "T0", o);
		assertEquals(3e-9, f.modelValues[0], 0.02 * 3e-9);
		assertEquals(1030, f.modelValues[1], 0.01 * W);
		assertTrue(f.after.rms < 0.7, f.after.toString());
		assertEquals(null, f.heldout);
	}

	/** Per-tile affines absorb what a centre shift does to the overlaps: the fit must say so. */
	@Test
	void affineTilesCannotPinTheCentreAndTheFitSaysSo() {
		final SyntheticMatches s = SyntheticMatches.report(1024);
		final RadialDivisionModel truth = RadialDivisionModel.division(1024, 1024, 1.2e-8, 515, 505);
		final List<PointMatch> m = s.matches(truth, 2500, 0.3, 0, 33);
		final FitOptions o = FitOptions.reportMethod();
		o.tileModel = org.overlaplens.model.TilePlacement.AFFINE;
		o.folds = 0;
		final LensFit f = LensEstimator.estimate(m, s.sizes, s.perturbedOffsets(2, 34), "T0", o);
		assertTrue(f.after.rms < 0.7, f.after.toString());
		assertTrue(f.warnings.stream().anyMatch(w -> w.contains("cannot pin the optical centre")), f.warnings.toString());
	}

	@Test
	void paperObjectiveThroughTheEstimatorKeepsTheOffsetsFixed() {
		final SyntheticMatches s = SyntheticMatches.report(W);
		final RadialDivisionModel truth = RadialDivisionModel.division(W, W, 3e-9, 1060, 990);
		final List<PointMatch> m = s.matches(truth, 800, 0.3, 0, 51);
		final FitOptions o = FitOptions.reportMethod();
		o.objective = Objective.PAPER;
		o.regularizer = Regularizer.R2;
		o.folds = 2;
		final LensFit f = LensEstimator.estimate(m, s.sizes, s.offsets, "T0", o);
		assertEquals("paper", f.objective);
		assertEquals(3e-9, f.modelValues[0], 0.05 * 3e-9);
		for (final String id : s.ids) assertEquals(s.offsets.get(id)[0], f.offsets.get(id)[0], 0);
		assertTrue(f.meanDistance > 0 && f.heldout != null && f.after.rms < f.before.rms);
		o.model = ModelChoice.POLYNOMIAL;
		assertThrows(OverlapLensException.class, () -> LensEstimator.estimate(m, s.sizes, s.offsets, "T0", o));
	}

	@Test
	void aFoldingModelIsRefused() {
		final SyntheticMatches s = SyntheticMatches.report(W);
		final RadialDivisionModel truth = RadialDivisionModel.division(W, W, 3e-9, 1024, 1024);
		final List<PointMatch> m = s.matches(truth, 300, 0.3, 0, 52);
		final IndexedMatches d = IndexedMatches.of(m, s.sizes, s.offsets, "T0");
		final ReprojectionProblem pr = new ReprojectionProblem(d, truth.identity(), org.overlaplens.model.TilePlacement.TRANSLATION);
		final double corner = Math.hypot(1024, 1024);
		final double[] theta = pr.pack(RadialDivisionModel.division(W, W, 1.2 / (corner * corner), 1024, 1024),
			d.initialPlacements(org.overlaplens.model.TilePlacement.TRANSLATION));
		final boolean[] all = new boolean[pr.n];
		java.util.Arrays.fill(all, true);
		final Solution folded = new Solution(theta, all, new double[pr.n], true, Double.NaN, new java.util.ArrayList<>());
		final Estimator e0 = new ReprojectionEstimator(d, pr, FitOptions.reportMethod(), null, "division", null);
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> FitSummary.of(d, pr, e0, folded,
			0, 1));
		assertTrue(e.getMessage().startsWith("refusing the fitted division model: folds"), e.getMessage());
	}

	@Test
	void tooFewMatchesAreRefusedWithTheCounts() {
		final SyntheticMatches s = SyntheticMatches.report(W);
		final LensModel truth = RadialDivisionModel.division(W, W, 3e-9, 1024, 1024);
		final List<PointMatch> m = s.matches(truth, 4, 0.3, 0, 41);
		final OverlapLensException e = assertThrows(OverlapLensException.class,
			() -> LensEstimator.estimate(m, s.sizes, s.offsets, "T0", FitOptions.reportMethod()));
		assertTrue(e.getMessage().contains("too few matches"), e.getMessage());
		assertTrue(e.getMessage().matches(".*(found \\d+, need at least \\d+|has \\d+).*"), e.getMessage());
	}

	@Test
	void repeatedRowsDoNotShrinkTheStandardErrors() {
		// issue 13: every row ten times gave standard errors sqrt(10) smaller
		final SyntheticMatches s = SyntheticMatches.report(W);
		final LensModel truth = RadialDivisionModel.division(W, W, 3e-9, 1060, 990);
		final List<PointMatch> m = s.matches(truth, 1000, 0.3, 0.02, 51);
		final List<PointMatch> tenfold = new java.util.ArrayList<>();
		for (int c = 0; c < 10; c++) for (final PointMatch p : m)
			tenfold.add(c % 2 == 0 ? p : new PointMatch(p.tileB, p.xb, p.yb, p.tileA, p.xa, p.ya));
		final LensFit once = LensEstimator.estimate(m, s.sizes, s.offsets, "T0", FitOptions.reportMethod());
		final LensFit ten = LensEstimator.estimate(tenfold, s.sizes, s.offsets, "T0", FitOptions.reportMethod());
		assertEquals(once.modelValues[0], ten.modelValues[0], 1e-6 * once.modelValues[0]);
		assertEquals(once.modelStandardErrors[0], ten.modelStandardErrors[0], 1e-6 * once.modelStandardErrors[0]);
		assertEquals(once.total, ten.total);
		assertTrue(ten.warnings.get(0).startsWith((tenfold.size() - m.size()) + " of " + tenfold.size() +
			" matches are exact repeats"), ten.warnings.toString());
	}

	@Test
	void oneCorrespondenceRepeatedIsRefusedNotFitted() {
		// issue 13: one match 500 times gave K = 0 with a standard error of 1e-25
		final SyntheticMatches s = SyntheticMatches.report(W);
		final PointMatch one = s.matches(RadialDivisionModel.division(W, W, 3e-9, 1024, 1024), 200, 0.3, 0, 52).get(0);
		final List<PointMatch> m = java.util.Collections.nCopies(500, one);
		final Map<String, int[]> sizes = new java.util.LinkedHashMap<>();
		sizes.put(one.tileA, s.sizes.get(one.tileA));
		sizes.put(one.tileB, s.sizes.get(one.tileB));
		final OverlapLensException e = assertThrows(OverlapLensException.class,
			() -> LensEstimator.estimate(m, sizes, s.offsets, one.tileA, FitOptions.reportMethod()));
		assertTrue(e.getMessage().contains("has 1;") && e.getMessage().endsWith("(499 of the 500 matches are exact " +
			"repeats (or within 0.01 px), counted once)"), e.getMessage());
	}

	@Test
	void nearDuplicatesCountOnceAndAreRefusedLikeTheFewTheyRepeat() {
		// the hunt: 12 distinct matches repeated 100 times with 1e-7 px jitter gave "no_distortion" with a 3x
		// uncertainty of 0.018 px; the 12 alone are refused
		final SyntheticMatches s = SyntheticMatches.report(W);
		final List<PointMatch> twelve = s.matches(RadialDivisionModel.division(W, W, 3e-9, 1024, 1024), 1000, 0.3, 0.02,
			61).subList(0, 12);
		final java.util.Random rnd = new java.util.Random(62);
		final List<PointMatch> jittered = new java.util.ArrayList<>();
		for (int c = 0; c < 100; c++) for (final PointMatch p : twelve) jittered.add(new PointMatch(p.tileA, p.xa + 1e-7 *
			rnd.nextGaussian(), p.ya + 1e-7 * rnd.nextGaussian(), p.tileB, p.xb + 1e-7 * rnd.nextGaussian(), p.yb + 1e-7 *
				rnd.nextGaussian()));
		// the 8 of them that one pair holds: too few for any model, with or without their 792 near-repeats
		final List<PointMatch> few = new java.util.ArrayList<>(), fewJittered = new java.util.ArrayList<>();
		for (final PointMatch p : twelve) if (few.size() < 8) few.add(p);
		for (final PointMatch p : jittered) if (fewJittered.size() < 800 && few.stream().anyMatch(q -> Math.abs(q.xa -
			p.xa) < 1e-3 && Math.abs(q.ya - p.ya) < 1e-3)) fewJittered.add(p);
		final OverlapLensException alone = assertThrows(OverlapLensException.class, () -> LensEstimator.estimate(few,
			s.sizes, s.offsets, "T0", FitOptions.reportMethod()));
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> LensEstimator.estimate(
			fewJittered, s.sizes, s.offsets, "T0", FitOptions.reportMethod()));
		assertTrue(e.getMessage().startsWith(alone.getMessage().substring(0, 30)), e.getMessage() + " / " + alone
			.getMessage());
		assertTrue(e.getMessage().contains("found 8 distinct (792 exact repeats (or within 0.01 px) counted once)"), e
			.getMessage());
		// all 12: the same model and standard errors as the 12 alone, not 100 times the information
		final LensFit once = LensEstimator.estimate(twelve, s.sizes, s.offsets, "T0", FitOptions.reportMethod());
		final LensFit many = LensEstimator.estimate(jittered, s.sizes, s.offsets, "T0", FitOptions.reportMethod());
		assertEquals(once.modelValues[0], many.modelValues[0], 1e-6 * Math.abs(once.modelValues[0]));
		assertEquals(once.modelStandardErrors[0], many.modelStandardErrors[0], 1e-6 * once.modelStandardErrors[0]);
		// matches 0.05 px apart are distinct measurements
		final List<PointMatch> apart = new java.util.ArrayList<>(twelve);
		for (final PointMatch p : twelve) apart.add(new PointMatch(p.tileA, p.xa + 0.05, p.ya, p.tileB, p.xb, p.yb));
		final List<String> notes = new java.util.ArrayList<>();
		assertEquals(24, DegenerateMatches.distinct(apart, notes).size());
		assertEquals(List.of(), notes);
	}

	@Test
	void aTileThatDuplicatesAnotherIsRefusedNamingBoth() {
		// issue 13: one image referenced by two patches at one place: every match of the pair has residual 0,
		// the robust scale collapsed and the fit rejected every real match (K = -1.25e-6 for +3e-8)
		final SyntheticMatches s = SyntheticMatches.report(W);
		final LensModel truth = RadialDivisionModel.division(W, W, 3e-9, 1060, 990);
		final List<PointMatch> m = new java.util.ArrayList<>(s.matches(truth, 1000, 0.3, 0.02, 53));
		final Map<String, int[]> sizes = new java.util.LinkedHashMap<>(s.sizes);
		final Map<String, double[]> offsets = new java.util.LinkedHashMap<>(s.offsets);
		sizes.put("T0copy", s.sizes.get("T0"));
		offsets.put("T0copy", s.offsets.get("T0"));
		final java.util.SplittableRandom rnd = new java.util.SplittableRandom(54);
		for (int i = 0; i < 300; i++) {
			final double x = W * rnd.nextDouble(), y = W * rnd.nextDouble();
			m.add(new PointMatch("T0", x, y, "T0copy", x, y));
		}
		final OverlapLensException e = assertThrows(OverlapLensException.class,
			() -> LensEstimator.estimate(m, sizes, offsets, "T0", FitOptions.reportMethod()));
		assertTrue(e.getMessage().startsWith("tiles 'T0' and 'T0copy' show bit-identical pixels: all 300 of their " +
			"matches have the same displacement (0.0, 0.0) px"), e.getMessage());
	}

	@Test
	void noiseFreeMatchesDoNotMakeTheRobustScaleRejectRealOnes() {
		// most matches exact, a third with 0.03 px localisation noise: a scale from the median alone (1e-9
		// floor) threw the noisy ones out as outliers; they are real matches
		final SyntheticMatches s = SyntheticMatches.report(W);
		final LensModel truth = RadialDivisionModel.division(W, W, 3e-9, 1060, 990);
		final List<PointMatch> m = new java.util.ArrayList<>(s.matches(truth, 1000, 0, 0, 55));
		final int exact = m.size();
		m.addAll(s.matches(truth, 500, 0.03, 0, 56));
		final LensFit f = LensEstimator.estimate(m, s.sizes, s.offsets, "T0", FitOptions.reportMethod());
		assertEquals(f.total, f.inliers, "of " + exact + " exact and " + (m.size() - exact) + " noisy");
		assertTrue(f.residualSigma >= ReprojectionEstimator.NOISE_FLOOR, "sigma " + f.residualSigma);
		assertEquals(ReprojectionEstimator.NOISE_FLOOR, ReprojectionEstimator.robustSigma(new double[] { 0, 0, 0, 1 }));
	}

	/**
	 * Enough matches for several chunks of the normal equations: the fit, its standard errors and the k-fold
	 * figure are the same bits on 1 and 3 threads.
	 */
	@Test
	void resultDoesNotDependOnTheThreadCount() {
		final SyntheticMatches s = SyntheticMatches.report(1024);
		final RadialDivisionModel truth = RadialDivisionModel.division(1024, 1024, 6e-9, 530, 500);
		final List<PointMatch> m = s.matches(truth, 40000, 0.3, 0.02, 9);
		assertTrue(m.size() >= 2 * NormalEquations.CHUNK, m.size() + " matches: too few for several chunks");
		LensFit first = null;
		for (final int threads : new int[] { 1, 3 }) {
			final FitOptions o = FitOptions.reportMethod();
			o.folds = 2;
			o.threads = threads;
			final LensFit f = LensEstimator.estimate(m, s.sizes, s.perturbedOffsets(2, 1), "T0", o);
			if (first == null) {
				first = f;
				continue;
			}
			assertArrayEquals(first.modelValues, f.modelValues, 0);
			assertArrayEquals(first.modelStandardErrors, f.modelStandardErrors, 0);
			for (final String id : s.ids) assertArrayEquals(first.offsets.get(id), f.offsets.get(id), 0, id);
			assertEquals(first.heldout.rms, f.heldout.rms, 0);
			assertEquals(first.inliers, f.inliers);
		}
	}
}
