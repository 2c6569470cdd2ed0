package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Arrays;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.overlaplens.match.TileGeometry;

class TileSetTest {

	@Test
	void unrotatedTilesArePlacedAtTheirWorldOffsetsTheFirstFixed() {
		final TileSet s = TileSet.placed(Arrays.asList(TileGeometry.translated("7", 100, 80, 10, 20), TileGeometry
			.translated("8", 100, 80, 95, 22)));
		assertEquals(Arrays.asList("7", "8"), s.ids());
		assertEquals("7", s.fixed());
		assertEquals(Collections.emptyList(), s.alsoFixed());
		assertArrayEquals(new int[] { 100, 80 }, s.tileSize());
		assertArrayEquals(new double[] { 10, 20 }, s.offsets().get("7"), 1e-12);
		assertArrayEquals(new double[] { 95, 22 }, s.offsets().get("8"), 1e-12);
	}

	@Test
	void aRotatedLayerIsPlacedInTheFixedTilesAxes() {
		// the whole layer turned by 90 degrees: tile 8 lies 90 px along the fixed tile's own x axis
		final double[] r = { 0, 1, -1, 0 };
		final TileGeometry a = new TileGeometry("a", 100, 100, new double[] { r[0], r[1], r[2], r[3], 500, 300 });
		final TileGeometry b = new TileGeometry("b", 100, 100, new double[] { r[0], r[1], r[2], r[3], 500, 390 });
		final TileSet s = TileSet.placed(Arrays.asList(a, b));
		assertArrayEquals(new double[] { 500, 300 }, s.offsets().get("a"), 1e-9);
		assertArrayEquals(new double[] { 590, 300 }, s.offsets().get("b"), 1e-9);
	}

	@Test
	void shiftingMovesEachTileAndKeepsTheFirstFixed() {
		final TileSet s = TileSet.placed(Arrays.asList(TileGeometry.translated("a", 64, 64, 0, 0), TileGeometry
			.translated("b", 64, 64, 50, 0))).shifted(new double[][] { { 0, 0 }, { 1.5, -2 } });
		assertEquals("a", s.fixed());
		assertArrayEquals(new double[] { 51.5, -2 }, s.offsets().get("b"), 1e-12);
		assertEquals(51.5, s.geometry().get(1).offsetX(), 1e-12);
	}

	@Test
	void offsetsGivenAsMapsAreKeptExactlyWithTheOtherFixedTiles() {
		final Map<String, int[]> sizes = new LinkedHashMap<>();
		final Map<String, double[]> offsets = new LinkedHashMap<>();
		for (final String id : new String[] { "0/a", "0/b", "1/a", "1/b", "1/c" }) sizes.put(id, new int[] { 64, 48 });
		offsets.put("0/a", new double[] { 0.1, 0.2 });
		offsets.put("0/b", new double[] { 60.3, 0.7 });
		offsets.put("1/a", new double[] { 1e-17, 3 });
		offsets.put("1/b", new double[] { 61, 3 });
		final TileSet s = new TileSet(sizes, offsets, "0/a", Collections.singletonList("1/a"));
		offsets.clear(); // a copy: the caller's map may change
		assertEquals(Arrays.asList("0/a", "0/b", "1/a", "1/b", "1/c"), s.ids());
		assertEquals(Collections.singletonList("1/a"), s.alsoFixed());
		assertArrayEquals(new double[] { 60.3, 0.7 }, s.offsets().get("0/b"), 0);
		assertArrayEquals(new double[] { 1e-17, 3 }, s.offsets().get("1/a"), 0);
		// a tile with a size but no offset (it has no matches) has no placement
		final List<TileGeometry> g = s.geometry();
		assertEquals(4, g.size());
		assertEquals(61, g.get(3).offsetX(), 0);
	}
}
