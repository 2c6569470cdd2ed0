package org.overlaplens.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.junit.jupiter.api.Test;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.RadialDivisionModel;

class RepresentativeTilesTest {

	static final int W = 256;

	/** A cols x rows grid with 15% overlap, ids "r<row>c<col>" (SyntheticMatches.grid's ids collide past 10). */
	static SyntheticMatches grid(final int cols, final int rows, final double dy) {
		final SyntheticMatches s = new SyntheticMatches(W, W);
		for (int r = 0; r < rows; r++) for (int c = 0; c < cols; c++)
			s.tile("r" + r + "c" + c, c * W * 0.85 + 0.3 * r, dy + r * W * 0.85 - 0.2 * c);
		return s;
	}

	static final RadialDivisionModel TRUTH = RadialDivisionModel.division(W, W, 1.2e-6, 0.52 * W, 0.47 * W);

	private static IndexedMatches data(final SyntheticMatches s, final List<PointMatch> m) {
		return IndexedMatches.of(m, s.sizes, s.offsets, s.ids.get(0));
	}

	@Test
	void aSmallMontageIsChosenOnAllItsTiles() {
		final SyntheticMatches s = grid(8, 8, 0);
		final IndexedMatches d = data(s, s.matches(TRUTH, 2000, 0.2, 0, 3));
		final RepresentativeTiles r = RepresentativeTiles.of(d);
		assertTrue(r.all());
		assertSame(d, r.matches);
	}

	@Test
	void aLargeMontageIsChosenOnFiveBlocksOfNineNeighbours() {
		final SyntheticMatches s = grid(20, 20, 0);
		final List<PointMatch> m = s.matches(TRUTH, 2000, 0.2, 0, 3);
		final RepresentativeTiles r = RepresentativeTiles.of(data(s, m));
		assertEquals(45, r.tiles);
		assertEquals(400, r.of);
		assertEquals(5, r.blocks);
		assertEquals(45, r.matches.ids.size());
		int anchors = 0;
		for (final boolean a : r.matches.anchor) if (a) anchors++;
		assertEquals(5, anchors, "each block is a montage of its own, with its own fixed tile");
		// the middle block: 3 x 3 tiles around the layer's centre (rows and columns 9.5 +- 2)
		final Set<String> ids = new HashSet<>(r.matches.ids);
		int middle = 0;
		for (int row = 8; row <= 11; row++) for (int col = 8; col <= 11; col++) if (ids.contains("r" + row + "c" + col))
			middle++;
		assertEquals(9, middle, ids.toString());
		assertTrue(ids.contains("r4c4") && ids.contains("r4c14") && ids.contains("r14c4") && ids.contains("r14c14"),
			"the quadrants' blocks: " + ids);
		// only matches inside the set, all of them
		int inside = 0;
		for (final PointMatch p : m) if (ids.contains(p.tileA) && ids.contains(p.tileB)) inside++;
		assertEquals(inside, r.matches.ta.length);
		assertEquals(new ArrayList<>(r.matches.ids), RepresentativeTiles.of(data(s, m)).matches.ids, "deterministic");
		final Map<String, Object> json = r.toJson();
		assertEquals("representative tiles", json.get("chosen_on"));
	}

	/** Two layers pooled (no matches between them, overlapping positions): each block stays in one layer. */
	@Test
	void blocksStayInsideOneConnectedMontage() {
		final SyntheticMatches a = grid(9, 9, 0), b = grid(9, 9, 0.5);
		final List<PointMatch> m = new ArrayList<>(a.matches(TRUTH, 2000, 0.2, 0, 3));
		final SyntheticMatches both = new SyntheticMatches(W, W);
		for (final String id : a.ids) both.tile("A" + id, a.offsets.get(id)[0], a.offsets.get(id)[1]);
		for (final String id : b.ids) both.tile("B" + id, b.offsets.get(id)[0], b.offsets.get(id)[1]);
		final List<PointMatch> pooled = new ArrayList<>();
		for (final PointMatch p : m) pooled.add(new PointMatch("A" + p.tileA, p.xa, p.ya, "A" + p.tileB, p.xb, p.yb));
		for (final PointMatch p : b.matches(TRUTH, 2000, 0.2, 0, 4)) pooled.add(new PointMatch("B" + p.tileA, p.xa,
			p.ya, "B" + p.tileB, p.xb, p.yb));
		final IndexedMatches d = IndexedMatches.of(pooled, both.sizes, both.offsets, "Ar0c0", java.util.Collections
			.singletonList("Br0c0"));
		final RepresentativeTiles r = RepresentativeTiles.of(d);
		assertNotNull(r.matches);
		for (int i = 0; i < r.matches.ta.length; i++)
			assertEquals(r.matches.ids.get(r.matches.ta[i]).charAt(0), r.matches.ids.get(r.matches.tb[i]).charAt(0));
		assertEquals(45, r.tiles);
	}
}
