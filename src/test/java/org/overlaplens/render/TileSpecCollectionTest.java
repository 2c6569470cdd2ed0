package org.overlaplens.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.overlaplens.OverlapLensException;
import org.overlaplens.util.Json;

class TileSpecCollectionTest {

	static String tile(final String id, final double z) {
		return "{\"tileId\": \"" + id + "\", \"z\": " + z + ", \"width\": 64.0, \"height\": 48.0, \"minIntensity\": 0.0, " +
			"\"maxIntensity\": 255.0, \"mipmapLevels\": {\"0\": {\"imageUrl\": \"file:/t/" + id + ".tif\"}}, " +
			"\"transforms\": {\"type\": \"list\", \"specList\": [{\"type\": \"leaf\", \"className\": " +
			"\"mpicbg.trakem2.transform.TranslationModel2D\", \"dataString\": \"1 2\"}]}, \"meshCellSize\": 64.0}";
	}

	static List<Map<String, Object>> unchanged(final TileSpecCollection c) {
		final List<Map<String, Object>> out = new ArrayList<>();
		for (final TileSpec t : c.tiles()) out.add(t.toJson());
		return out;
	}

	@Test
	void everyShapeReadsAndWritesBackAsItWas() throws Exception {
		for (final String text : new String[] { "[" + tile("a", 1) + ", " + tile("b", 1) + "]",
			"{\"transformIdToSpecMap\": {}, \"tileIdToSpecMap\": {\"a\": " + tile("a", 1) + ", \"b\": " + tile("b", 1) + "}}",
			"{\"tileSpecs\": [" + tile("a", 1) + ", " + tile("b", 1) + "], \"transformSpecs\": []}" })
		{
			final Object json = Json.parse(text);
			final TileSpecCollection c = TileSpecCollection.parse(json, "s.json");
			assertEquals(2, c.tiles().size());
			final TileSpec a = c.tiles().get(0);
			assertEquals("a", a.tileId);
			assertEquals(64, a.width);
			assertEquals(48, a.height);
			assertEquals(1.0, a.z);
			assertEquals(255.0, a.maxIntensity);
			assertEquals("file:/t/a.tif", a.imageUrl);
			assertEquals(json, c.toJson(unchanged(c)));
		}
	}

	@Test
	void badSpecsFailWithOneLineNamingTheFile() throws Exception {
		final String[][] cases = { { "{\"foo\": 1}", "is not render tile specs" }, { "[]", "holds no tile specs" },
			{ "[" + tile("a", 0) + ", " + tile("a", 0) + "]", "tile id \"a\" appears twice" },
			{ "[" + tile("a", 0).replace("\"width\": 64.0, ", "") + "]", "tile a: \"width\" (the image's size in pixels) is missing" },
			{ "[" + tile("a", 0).replace("\"0\"", "\"1\"") + "]", "tile a: no mipmapLevels \"0\"" },
			{ "[" + tile("a", 0).replace("\"width\": 64.0", "\"width\": 64.5") + "]", "must be a positive integer" } };
		for (final String[] c : cases) {
			final OverlapLensException e = assertThrows(OverlapLensException.class, () -> TileSpecCollection.parse(Json
				.parse(c[0]), "s.json"));
			assertTrue(e.getMessage().startsWith("s.json: ") && e.getMessage().contains(c[1]), e.getMessage());
		}
	}
}
