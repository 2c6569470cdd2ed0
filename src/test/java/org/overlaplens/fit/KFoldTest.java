package org.overlaplens.fit;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.model.TilePlacement;

class KFoldTest {

	/** An estimator that records what it was asked to train on and answers the full fit's solution. */
	private static final class Recording implements Estimator {
		final List<boolean[]> trains = new ArrayList<>();

		@Override
		public String objective() {
			return "recording";
		}

		@Override
		public Solution fit() {
			throw new UnsupportedOperationException();
		}

		@Override
		public double[] refit(final boolean[] train, final Solution full) {
			trains.add(train.clone());
			return full.theta;
		}
	}

	/**
	 * Any estimator: each inlier is held out by exactly one fold and trained on by the others, outliers by none,
	 * the full solution stays as it was, and at the truth the held-out residuals are those of the exact matches.
	 */
	@Test
	void everyInlierIsHeldOutOnceAndOutliersNever() {
		final SyntheticMatches s = SyntheticMatches.report(1024);
		final RadialDivisionModel truth = RadialDivisionModel.division(1024, 1024, 6e-9, 530, 500);
		final List<PointMatch> m = s.matches(truth, 200, 0, 0, 5);
		final IndexedMatches d = IndexedMatches.of(m, s.sizes, s.offsets, "T0");
		final ReprojectionProblem pr = new ReprojectionProblem(d, truth.identity(), TilePlacement.TRANSLATION);
		final double[] theta = pr.pack(truth, d.initialPlacements(TilePlacement.TRANSLATION));
		final boolean[] inlier = new boolean[pr.n];
		int nIn = 0;
		for (int i = 0; i < pr.n; i++) if (inlier[i] = i % 9 != 0) nIn++;
		final Solution full = new Solution(theta.clone(), inlier.clone(), new double[pr.n], true, Double.NaN,
			new ArrayList<>());
		final Recording e = new Recording();
		final ResidualStats held = KFold.heldout(e, pr, full, 4, 3);
		assertEquals(4, e.trains.size());
		assertEquals(nIn, held.count);
		assertEquals(0, held.max, 1e-7);
		for (int i = 0; i < pr.n; i++) {
			int trained = 0;
			for (final boolean[] t : e.trains) if (t[i]) trained++;
			if (inlier[i]) assertEquals(3, trained, "inlier " + i);
			else assertEquals(0, trained, "outlier " + i);
		}
		assertArrayEquals(theta, full.theta, 0);
		assertArrayEquals(inlier, full.inlier);
	}

	/** The reprojection estimator's refits use their own weights: the full fit gives the same bits again. */
	@Test
	void refitsLeaveTheFullFitAlone() {
		final SyntheticMatches s = SyntheticMatches.report(1024);
		final RadialDivisionModel truth = RadialDivisionModel.division(1024, 1024, 6e-9, 530, 500);
		final List<PointMatch> m = s.matches(truth, 300, 0.3, 0.05, 8);
		final IndexedMatches d = IndexedMatches.of(m, s.sizes, s.perturbedOffsets(2, 4), "T0");
		final ReprojectionProblem pr = new ReprojectionProblem(d, truth.identity(), TilePlacement.TRANSLATION);
		final Estimator e = new ReprojectionEstimator(d, pr, FitOptions.reportMethod(), null, "division", null);
		final Solution first = e.fit();
		final ResidualStats held = KFold.heldout(e, pr, first, 5, 1);
		final Solution again = e.fit();
		assertArrayEquals(first.theta, again.theta, 0);
		assertArrayEquals(first.inlier, again.inlier);
		assertTrue(held.rms > 0 && held.rms < 1, held.toString());
		assertFalse(held.count == pr.n, "the outliers were held out too");
	}

	@Test
	void shuffleIsAPermutationFixedByTheSeed() {
		final int[] a = KFold.shuffled(50, 7), b = KFold.shuffled(50, 7);
		assertArrayEquals(a, b);
		final boolean[] seen = new boolean[50];
		for (final int i : a) seen[i] = true;
		for (final boolean v : seen) assertTrue(v);
		assertFalse(java.util.Arrays.equals(a, KFold.shuffled(50, 8)));
	}
}
