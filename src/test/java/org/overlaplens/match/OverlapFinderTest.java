package org.overlaplens.match;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

class OverlapFinderTest {

	/** The report's Table 1 at full size: 12288 px tiles. */
	private static List<TileGeometry> table1() {
		final List<TileGeometry> t = new ArrayList<>();
		for (int i = 0; i < 4; i++)
			t.add(TileGeometry.translated("" + i, 12288, 12288, SyntheticMontage.TABLE1[i][0],
				SyntheticMontage.TABLE1[i][1]));
		return t;
	}

	@Test
	void reportGeometryGivesSixPairsTallWideAndTheFourWayRegion() {
		final List<TileGeometry> tiles = table1();
		final List<Overlap> pairs = OverlapFinder.pairs(tiles);
		assertEquals(6, pairs.size(), "all four tiles share a corner, so every pair overlaps");
		final Overlap tall = pairs.get(0);
		assertEquals("T0,T1", tall.label());
		assertEquals("tall", tall.kind());
		// in T0's frame: x from T1's left edge to T0's right edge, y down to T1's bottom edge
		assertRect(tall.rect(0), 11081.8, 0, 12288, 12288 - 10.1);
		assertRect(tall.rect(1), 0, 10.1, 12288 - 11081.8, 12288);
		final Overlap wide = pairs.get(1);
		assertEquals("T0,T2", wide.label());
		assertEquals("wide", wide.kind());
		assertRect(wide.rect(0), 90.4, 11012.2, 12288, 12288);
		assertRect(wide.rect(1), 0, 0, 12288 - 90.4, 12288 - 11012.2);

		final Overlap four = OverlapFinder.shared(tiles, 0, 1, 2, 3);
		assertEquals("4-way", four.kind());
		// the report's "1200 x 1200" region: x from 11081.8, y from 11019.8 (T3's top) to T0's corner
		assertRect(four.rect(0), 11081.8, 11019.8, 12288, 12288 - 10.1);
		assertRect(four.rect(3), 11081.8 - 11027.6, 0, 12288 - 11027.6, 12288 - 10.1 - 11019.8);
		assertEquals(four.rect(0).width(), four.rect(2).width(), 1e-9);
	}

	@Test
	void distantTilesDoNotOverlap() {
		final List<TileGeometry> tiles = Arrays.asList(TileGeometry.translated("a", 100, 100, 0, 0), TileGeometry
			.translated("b", 100, 100, 100, 0), TileGeometry.translated("c", 100, 100, 250, 0));
		assertTrue(OverlapFinder.pairs(tiles).isEmpty(), "touching edges share no area");
		assertNull(OverlapFinder.shared(tiles, 0, 1));
	}

	@Test
	void affineOverlapBoundsEveryPointOfTheIntersectionTightly() {
		final double a = Math.toRadians(3), s = 1.02;
		final TileGeometry t0 = TileGeometry.translated("a", 1000, 800, 0, 0);
		final TileGeometry t1 = new TileGeometry("b", 1000, 800, new double[] { s * Math.cos(a), s * Math.sin(a), -s *
			Math.sin(a), s * Math.cos(a), 850, 40 });
		final Overlap o = OverlapFinder.shared(Arrays.asList(t0, t1), 0, 1);
		assertNotNull(o);
		final SplittableRandom rnd = new SplittableRandom(1);
		final double[] p = new double[2];
		final double[][] ext = { { 1e9, 1e9, -1e9, -1e9 }, { 1e9, 1e9, -1e9, -1e9 } };
		for (int i = 0; i < 200000; i++) {
			final double wx = 700 + rnd.nextDouble() * 400, wy = -100 + rnd.nextDouble() * 1000;
			t0.toLocal(wx, wy, p);
			final boolean in0 = p[0] >= 0 && p[1] >= 0 && p[0] < 1000 && p[1] < 800;
			final double x0 = p[0], y0 = p[1];
			t1.toLocal(wx, wy, p);
			final boolean in1 = p[0] >= 0 && p[1] >= 0 && p[0] < 1000 && p[1] < 800;
			if (!in0 || !in1) continue;
			final double[][] loc = { { x0, y0 }, { p[0], p[1] } };
			for (int k = 0; k < 2; k++) {
				assertTrue(o.rect(k).grow(1e-6).contains(loc[k][0], loc[k][1]), "point inside the rectangle of tile " + k);
				ext[k][0] = Math.min(ext[k][0], loc[k][0]);
				ext[k][1] = Math.min(ext[k][1], loc[k][1]);
				ext[k][2] = Math.max(ext[k][2], loc[k][0]);
				ext[k][3] = Math.max(ext[k][3], loc[k][1]);
			}
		}
		for (int k = 0; k < 2; k++)
			assertRect(o.rect(k), ext[k][0], ext[k][1], ext[k][2], ext[k][3], 3.0);
	}

	@Test
	void featureRegionIsTheUnionOfTheTilesOverlapsPlusAMargin() {
		final List<TileGeometry> tiles = table1();
		final List<Overlap> overlaps = new ArrayList<>(OverlapFinder.pairs(tiles));
		overlaps.add(OverlapFinder.shared(tiles, 0, 1, 2, 3));
		final List<Rect> r0 = OverlapFinder.featureRegion(0, overlaps, 50);
		// T0 takes part in (T0,T1), (T0,T2), (T0,T3) and the 4-way region; the last two lie inside the first
		assertEquals(2, r0.size(), r0.toString());
		assertRect(r0.get(0), 11081.8 - 50, 0, 12288, 12288);
		assertRect(r0.get(1), 90.4 - 50, 11012.2 - 50, 12288, 12288);
		final List<Rect> r3 = OverlapFinder.featureRegion(3, overlaps, 0);
		assertEquals(2, r3.size(), r3.toString());
		assertTrue(OverlapFinder.inRegion(r3, 10, 10));
		assertTrue(!OverlapFinder.inRegion(r3, 6000, 6000));
		// the same result for the overlaps in another order
		final List<Overlap> reversed = new ArrayList<>(overlaps);
		java.util.Collections.reverse(reversed);
		assertEquals(r0, OverlapFinder.featureRegion(0, reversed, 50));
		// the same overlap twice gives one rectangle
		final List<Overlap> twice = new ArrayList<>(overlaps);
		twice.addAll(overlaps);
		assertEquals(r0, OverlapFinder.featureRegion(0, twice, 50));
	}

	private static void assertRect(final Rect r, final double x0, final double y0, final double x1,
		final double y1)
	{
		assertRect(r, x0, y0, x1, y1, 1e-6);
	}

	private static void assertRect(final Rect r, final double x0, final double y0, final double x1, final double y1,
		final double tol)
	{
		final String m = r + " vs [" + x0 + "," + x1 + ") x [" + y0 + "," + y1 + ")";
		assertEquals(x0, r.x0, tol, m);
		assertEquals(y0, r.y0, tol, m);
		assertEquals(x1, r.x1, tol, m);
		assertEquals(y1, r.y1, tol, m);
	}
}
