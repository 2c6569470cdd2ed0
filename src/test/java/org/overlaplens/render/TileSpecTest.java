package org.overlaplens.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.overlaplens.util.Json;

class TileSpecTest {

	static final String LENS_AND_PLACEMENT = "{\"tileId\": \"a\", \"z\": 1.0, \"minX\": -7.5, \"minY\": -6.0, " +
		"\"maxX\": 70.5, \"maxY\": 55.0, \"width\": 64.0, \"height\": 48.0, \"mipmapLevels\": {\"0\": {\"imageUrl\": " +
		"\"file:/t/a.tif\"}}, \"transforms\": {\"type\": \"list\", \"specList\": [{\"type\": \"ref\", \"refId\": \"lens\"}, " +
		"{\"type\": \"leaf\", \"className\": \"mpicbg.trakem2.transform.TranslationModel2D\", \"dataString\": \"1 2\"}]}, " +
		"\"meshCellSize\": 64.0}";

	@Test
	void newTransformsDropTheBoundingBoxTheOldOnesGave() throws Exception {
		final TileSpec t = TileSpec.parse(Json.parse(LENS_AND_PLACEMENT), "s.json", "#0");
		assertEquals(70.5, ((Number) t.toJson().get("maxX")).doubleValue(), "kept as read");
		final Map<String, Object> m = t.toJson("file:/u/a.tif", TransformSpec.list(new ArrayList<>()));
		// render derives minX..maxY only where they are missing, so stale ones would place the tile wrongly in queries
		for (final String k : new String[] { "minX", "minY", "maxX", "maxY" }) assertFalse(m.containsKey(k), k);
		assertTrue(m.containsKey("meshCellSize"));
		assertEquals(64.0, ((Number) m.get("width")).doubleValue());
	}

	@Test
	void aNewImageAloneKeepsTheBoundingBox() throws Exception {
		final TileSpec t = TileSpec.parse(Json.parse(LENS_AND_PLACEMENT), "s.json", "#0");
		final Map<String, Object> m = t.toJson("file:/u/a.tif", null);
		assertEquals(-7.5, ((Number) m.get("minX")).doubleValue());
		assertEquals("file:/u/a.tif", ((Map<?, ?>) ((Map<?, ?>) m.get("mipmapLevels")).get("0")).get("imageUrl"));
	}
}
