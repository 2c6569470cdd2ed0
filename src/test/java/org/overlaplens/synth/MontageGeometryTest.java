package org.overlaplens.synth;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.Test;

class MontageGeometryTest {

	@Test
	void twoByTwoIsTable1ScaledToTheTile() {
		final List<MontageGeometry.Tile> full = MontageGeometry.grid(12288, 2, 2, 1).tiles();
		assertEquals(11081.8, full.get(1).x, 1e-9);
		assertEquals(-10.1, full.get(1).y, 1e-9);
		assertEquals(90.4, full.get(2).x, 1e-9);
		assertEquals(11012.2, full.get(2).y, 1e-9);
		assertEquals(11027.6, full.get(3).x, 1e-9);
		assertEquals(11019.8, full.get(3).y, 1e-9);
		final List<MontageGeometry.Tile> small = MontageGeometry.grid(2048, 2, 2, 1).tiles();
		assertEquals(11081.8 / 6, small.get(1).x, 1e-9);
		assertEquals(11019.8 / 6, small.get(3).y, 1e-9);
		assertEquals("tile_r1_c0", small.get(2).name);
		assertEquals(1, small.get(2).row);
		assertEquals(0, small.get(2).column);
	}

	@Test
	void largerGridsOverlapByAboutTenPercentWithSmallIrregularities() {
		final MontageGeometry g = MontageGeometry.grid(1000, 4, 3, 7);
		assertEquals(12, g.tiles().size());
		assertEquals("4x3", g.layout());
		boolean irregular = false;
		for (final MontageGeometry.Tile t : g.tiles()) {
			assertEquals(t.index, t.row * 4 + t.column);
			assertEquals(t.column * 900, t.x, 8.0001);
			assertEquals(t.row * 900, t.y, 8.0001);
			irregular |= t.index > 0 && Math.abs(t.x - t.column * 900) > 0.5;
			if (t.column > 0) {
				final double overlap = 1000 - (t.x - g.tiles().get(t.index - 1).x);
				assertTrue(overlap > 80 && overlap < 120, "overlap " + overlap);
			}
		}
		assertTrue(irregular);
		assertEquals(0, g.tiles().get(0).x);
		// seeded: same seed, same layout; another seed, another one
		assertEquals(g.tiles().get(5).x, MontageGeometry.grid(1000, 4, 3, 7).tiles().get(5).x);
		assertTrue(g.tiles().get(5).x != MontageGeometry.grid(1000, 4, 3, 8).tiles().get(5).x);
	}

	@Test
	void refusesDegenerateLayouts() {
		assertThrows(IllegalArgumentException.class, () -> MontageGeometry.grid(1000, 0, 2, 1));
		assertThrows(IllegalArgumentException.class, () -> MontageGeometry.grid(8, 2, 2, 1));
	}

	@Test
	void anOverlapMakesEveryLayoutARegularGridScaledPerAxis() {
		final MontageGeometry g = MontageGeometry.grid(1280, 1080, 3, 3, 7, 0.2);
		assertEquals(1280, g.tileSize);
		assertEquals(1080, g.tileHeight);
		for (final MontageGeometry.Tile t : g.tiles()) {
			assertEquals(t.column * 0.8 * 1280, t.x, MontageGeometry.JITTER * 1280 + 0.05);
			assertEquals(t.row * 0.8 * 1080, t.y, MontageGeometry.JITTER * 1080 + 0.05);
		}
		// 2x2 with an overlap is a grid too, not Table 1; without one it stays Table 1, y scaled by the height
		final MontageGeometry half = MontageGeometry.grid(1000, 1000, 2, 2, 7, 0.5);
		assertEquals(500, half.tiles().get(1).x, MontageGeometry.JITTER * 1000 + 0.05);
		final MontageGeometry table = MontageGeometry.grid(12288, 6144, 2, 2, 7, Double.NaN);
		assertEquals(11081.8, table.tiles().get(1).x, 1e-9);
		assertEquals(11012.2 / 2, table.tiles().get(2).y, 1e-9);
		assertThrows(IllegalArgumentException.class, () -> MontageGeometry.grid(1000, 1000, 2, 2,
			7, 0.95));
	}
}
