package org.overlaplens.match;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

import org.junit.jupiter.api.Test;
import org.overlaplens.sift.Feature;

class TracksTest {

	@Test
	void pointsSeenByAllFourTilesFormTracksOfFour() {
		final SyntheticMontage m = SyntheticMontage.report(2048, 0.004, 31);
		final List<FeatureIndex> idx = new ArrayList<>();
		for (final List<Feature> f : m.features) idx.add(new FeatureIndex(f));
		final List<PairMatches> pairs = new WindowMatcher().matchPairs(OverlapFinder.pairs(m.tiles), m.tiles, idx);
		final Tracks tracks = Tracks.build(new int[] { idx.get(0).size(), idx.get(1).size(), idx.get(2).size(), idx.get(
			3).size() }, pairs);
		final Tracks four = tracks.withAtLeast(4);
		// specimen points seen by all four tiles
		final Set<Integer> seen = new HashSet<>();
		for (final int id : m.pointIds.get(0))
			if (id >= 0) seen.add(id);
		for (int t = 1; t < 4; t++) {
			final Set<Integer> s = new HashSet<>();
			for (final int id : m.pointIds.get(t))
				if (id >= 0) s.add(id);
			seen.retainAll(s);
		}
		int consistent = 0;
		for (int k = 0; k < four.size(); k++) {
			final int[] tr = four.track(k);
			final int id = m.pointIds.get(0)[tr[0]];
			boolean same = id >= 0;
			for (int t = 1; t < 4; t++) same &= m.pointIds.get(t)[tr[t]] == id;
			if (same) consistent++;
		}
		final String what = four.size() + " tracks of 4, " + consistent + " consistent, " + seen.size() +
			" points seen by all four, " + tracks.contradictory() + " contradictory";
		assertTrue(seen.size() > 50, what);
		assertTrue(consistent > 0.95 * seen.size(), what);
		assertTrue(consistent > 0.98 * four.size(), what);
		// the report's M: n x |T| positions
		final double[][] mm = four.positions(m.features);
		assertEquals(four.size(), mm.length);
		assertEquals(8, mm[0].length);
		assertEquals(m.features.get(2).get(four.track(0)[2]).x, mm[0][4], 0);
	}

	@Test
	void chainsJoinContradictionsAreDroppedAndOrderDoesNotMatter() {
		// tile 0 feature 0 ~ tile 1 feature 2 ~ tile 2 feature 1: one track of 3
		// tile 0 feature 1 ~ tile 1 feature 0 and tile 1 feature 1 ~ tile 0 feature 1 as well: contradictory
		final List<PairMatches> pairs = new ArrayList<>(Arrays.asList(new PairMatches(0, 1, Arrays.asList(
			new FeatureMatch(0, 2, 5), new FeatureMatch(1, 0, 5), new FeatureMatch(1, 1, 5))), new PairMatches(1, 2,
				Collections.singletonList(new FeatureMatch(2, 1, 7))), new PairMatches(0, 2, Collections.singletonList(
					new FeatureMatch(3, 0, 9)))));
		final Tracks t = Tracks.build(new int[] { 4, 3, 2 }, pairs);
		assertEquals(1, t.contradictory());
		assertEquals(2, t.size());
		assertEquals(Arrays.toString(new int[] { 0, 2, 1 }), Arrays.toString(t.track(0)));
		assertEquals(Arrays.toString(new int[] { 3, -1, 0 }), Arrays.toString(t.track(1)));
		assertEquals(3, t.length(0));
		Collections.reverse(pairs);
		final Tracks r = Tracks.build(new int[] { 4, 3, 2 }, pairs);
		assertEquals(Arrays.toString(t.track(0)), Arrays.toString(r.track(0)));
		assertEquals(Arrays.toString(t.track(1)), Arrays.toString(r.track(1)));
	}
}
