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
}
