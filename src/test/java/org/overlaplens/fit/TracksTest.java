package org.overlaplens.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class TracksTest {

	@Test
	void matchesSharingAnObservationJoinIntoOneTrack() {
		// a 4-way point: (0: 10,10) matched to 1, 2 and 3; (1) also matched to (3); plus a separate pair
		final int[] ta = { 0, 0, 0, 1, 0 }, tb = { 1, 2, 3, 3, 1 };
		final double[] xa = { 10, 10, 10, 5, 50 }, ya = { 10, 10, 10, 6, 50 };
		final double[] xb = { 5, 11, 4, 4, 45 }, yb = { 6, 2, 3, 3, 49 };
		final Tracks t = Tracks.build(ta, xa, ya, tb, xb, yb, null);
		assertEquals(2, t.count());
		assertEquals(4, t.start[1] - t.start[0]);
		assertEquals(2, t.start[2] - t.start[1]);
		final boolean[] use = { true, false, false, false, true };
		assertEquals(2, Tracks.build(ta, xa, ya, tb, xb, yb, use).count());
	}
}
