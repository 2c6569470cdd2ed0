package org.overlaplens.fit;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.RadialDivisionModel;

/** Issue 25 item 2: the choice on a stratified subsample, the chosen candidate's fit on all matches. */
class MatchSubsampleTest {

	static final int W = 768;

	private static IndexedMatches data(final SyntheticMatches s, final List<PointMatch> m) {
		return IndexedMatches.of(m, s.sizes, s.perturbedOffsets(3, 2), s.ids.get(0));
	}

	/** Per (tile pair, block of the first end): the count of rows, among all or among the given ones. */
	private static Map<Long, Integer> strata(final IndexedMatches d, final int[] rows) {
		final Map<Long, Integer> c = new HashMap<>();
		final int nt = d.ids.size();
		for (int k = 0; k < (rows == null ? d.ta.length : rows.length); k++) {
			final int i = rows == null ? k : rows[k];
			final long key = ((long) Math.min(d.ta[i], d.tb[i]) * nt + Math.max(d.ta[i], d.tb[i])) * 9 + SpatialFolds.index(
				d.xa[i], d.ya[i], d.width, d.height, 3);
			c.merge(key, 1, Integer::sum);
		}
		return c;
	}

	@Test
	void keepsEveryStratumsShareDeterministically() {
		final SyntheticMatches s = SyntheticMatches.grid(W, 3, 3, 0.25);
		final List<PointMatch> m = s.matches(RadialDivisionModel.division(W, W, 1.5e-8, 400, 370), 4000, 0.3, 0.02, 41);
		final IndexedMatches d = data(s, m);
		final int limit = MatchSubsample.LIMIT;
		try {
			MatchSubsample.LIMIT = d.ta.length;
			assertNull(MatchSubsample.rows(d, 3, 1), "up to the limit: all matches");
			MatchSubsample.LIMIT = d.ta.length / 4;
			final int[] r = MatchSubsample.rows(d, 3, 1);
			assertArrayEquals(r, MatchSubsample.rows(d, 3, 1), "the same rows every time");
			assertFalse(Arrays.equals(r, MatchSubsample.rows(d, 3, 2)), "another seed, other rows");
			for (int i = 1; i < r.length; i++) assertTrue(r[i] > r[i - 1], "ascending, no repeats");
			assertEquals(MatchSubsample.LIMIT, r.length, 0.1 * MatchSubsample.LIMIT, "about the limit: " + r.length);
			// every stratum keeps its share (rounded, at least MIN_PER_STRATUM): the blocks and pairs as in all matches
			final Map<Long, Integer> all = strata(d, null), kept = strata(d, r);
			final double rate = (double) MatchSubsample.LIMIT / d.ta.length;
			for (final Map.Entry<Long, Integer> e : all.entrySet()) {
				final int want = Math.min(e.getValue(), Math.max(MatchSubsample.MIN_PER_STRATUM, (int) Math.round(rate * e
					.getValue())));
				assertEquals(want, (int) kept.getOrDefault(e.getKey(), 0), "stratum " + e.getKey());
			}
			// the subset keeps the tiles, offsets and the fixed tile
			final IndexedMatches sub = d.subset(r);
			assertEquals(d.ids, sub.ids);
			assertEquals(r.length, sub.ta.length);
			assertEquals(d.xb[r[7]], sub.xb[7]);
			assertTrue(sub.anchor[0]);
		}
		finally {
			MatchSubsample.LIMIT = limit;
		}
	}

	@Test
	void theChoiceOnASubsampleIsTheChoiceOnAllAndTheFinalFitUsesAllMatches() {
		final SyntheticMatches s = SyntheticMatches.grid(W, 3, 3, 0.25);
		final List<PointMatch> m = s.matches(RadialDivisionModel.division(W, W, 1.5e-8, 400, 370), 1600, 0.3, 0.02, 41);
		final FitOptions o = new FitOptions();
		o.tileModelAuto = false; // the model's choice is enough here, and half the time
		o.folds = 0;
		final LensFit all = LensEstimator.estimate(m, s.sizes, s.perturbedOffsets(3, 2), s.ids.get(0), o);
		final int limit = MatchSubsample.LIMIT;
		final LensFit sub;
		try {
			MatchSubsample.LIMIT = m.size() / 3;
			sub = LensEstimator.estimate(m, s.sizes, s.perturbedOffsets(3, 2), s.ids.get(0), o);
		}
		finally {
			MatchSubsample.LIMIT = limit;
		}
		assertEquals(all.modelChoice.last().chosen().label(), sub.modelChoice.last().chosen().label());
		assertEquals(all.tileModel, sub.tileModel);
		assertEquals(m.size(), sub.total, "the chosen candidate's fit is on all matches");
		assertEquals(all.inliers, sub.inliers, 0.01 * all.inliers);
		assertEquals(all.modelValues[0], sub.modelValues[0], 1e-3 * Math.abs(all.modelValues[0]), "the same optimum");
		assertEquals(0, all.modelChoice.matchesTotal - all.modelChoice.matchesUsed, "no subsample below the limit");
		assertEquals(m.size(), sub.modelChoice.matchesTotal);
		assertTrue(sub.modelChoice.matchesUsed < m.size() / 2, "chose on " + sub.modelChoice.matchesUsed);
		final Object rec = sub.modelChoice.toJson().get("choice_subsample");
		assertTrue(rec instanceof Map && ((Map<?, ?>) rec).get("of").equals(m.size()), String.valueOf(rec));
		assertNull(all.modelChoice.toJson().get("choice_subsample"));
	}
}
