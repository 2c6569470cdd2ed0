package org.overlaplens.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Map;

import org.junit.jupiter.api.Test;
import org.overlaplens.OverlapLensException;
import org.overlaplens.util.Json;

class TilePlacementSpecTest {

	static TileSpecCollection specs(final String tileTransforms) throws Exception {
		return TileSpecCollection.parse(Json.parse("{\"transformIdToSpecMap\": {\"L\": " + Json.write(LensCorrectionSpec
			.of("1 2 ").toJson()) + "}, \"tileIdToSpecMap\": {\"t\": {\"tileId\": \"t\", \"z\": 3, \"width\": 100, " +
			"\"height\": 80, \"mipmapLevels\": {\"0\": {\"imageUrl\": \"file:/a.tif\"}}, \"transforms\": " + tileTransforms +
			"}}}"), "s.json");
	}

	@Test
	void trailingAffinesComposeInOrderAndWhatComesBeforeStays() throws Exception {
		final TileSpecCollection c = specs("{\"type\": \"list\", \"specList\": [{\"type\": \"ref\", \"refId\": \"L\"}, " +
			"{\"className\": \"mpicbg.trakem2.transform.AffineModel2D\", \"dataString\": \"2 0 0 3 0 0\"}, " +
			"{\"className\": \"mpicbg.trakem2.transform.TranslationModel2D\", \"dataString\": \"10 20\"}]}");
		final TilePlacementSpec p = TilePlacementSpec.of(c.tiles().get(0), c.shared(), "s.json");
		// first scale, then translate: x_w = 2 x + 10, y_w = 3 y + 20
		assertArrayEquals(new double[] { 2, 0, 0, 3, 10, 20 }, p.affine, 1e-12);
		assertEquals(1, p.nonAffine.size());
		assertTrue(TilePlacementSpec.isLensCorrection(p.nonAffine.get(0)));
	}

	@Test
	void theLensCorrectionIsRemovedAndTheRestKept() throws Exception {
		final TileSpecCollection c = specs("[{\"type\": \"ref\", \"refId\": \"L\"}, {\"className\": " +
			"\"mpicbg.trakem2.transform.TranslationModel2D\", \"dataString\": \"10 20\"}]");
		final TileSpec t = c.tiles().get(0);
		final TransformSpec kept = TilePlacementSpec.withoutLensCorrection(t.transforms, c.shared(), "s.json", "t");
		assertEquals(1, kept.children().size());
		assertEquals("10 20", kept.children().get(0).dataString());
		assertNull(TilePlacementSpec.withoutLensCorrection(kept, c.shared(), "s.json", "t"), "nothing left to remove");
		final Map<String, Object> json = t.toJson("file:/b.tif", kept);
		assertEquals("{0={imageUrl=file:/b.tif}}", json.get("mipmapLevels").toString());
		assertEquals(3.0, json.get("z"));
	}

	@Test
	void aSharedCalibrationWithAnAffinePartLosesItsLensLeafAndKeepsItsAffine() throws Exception {
		// render's production calibrations are lists: [NonLinearCoordinateTransform, AffineModel2D]
		final TileSpecCollection c = TileSpecCollection.parse(Json.parse("{\"transformIdToSpecMap\": {\"cal\": " +
			"{\"id\": \"cal\", \"type\": \"list\", \"specList\": [{\"className\": \"" + TilePlacementSpec.MPICBG_LENS +
			"\", \"dataString\": \"1 2 \"}, {\"className\": \"mpicbg.trakem2.transform.AffineModel2D\", \"dataString\": " +
			"\"1.01 0 0 0.99 0 0\"}]}}, \"tileIdToSpecMap\": {\"t\": {\"tileId\": \"t\", \"width\": 100, \"height\": 80, " +
			"\"mipmapLevels\": {\"0\": {\"imageUrl\": \"file:/a.tif\"}}, \"transforms\": {\"type\": \"list\", " +
			"\"specList\": [{\"type\": \"ref\", \"refId\": \"cal\"}, {\"className\": " +
			"\"mpicbg.trakem2.transform.TranslationModel2D\", \"dataString\": \"10 20\"}]}}}}"), "s.json");
		final TransformSpec kept = TilePlacementSpec.withoutLensCorrection(c.tiles().get(0).transforms, c.shared(),
			"s.json", "t");
		final java.util.List<String> data = new java.util.ArrayList<>();
		for (final TransformSpec l : kept.leaves(c.shared(), "s.json", "t")) {
			assertTrue(!TilePlacementSpec.isLensCorrection(l), l.toString());
			data.add(l.dataString());
		}
		// the pixels now hold the lens part; the calibration's affine part and the placement still apply, in order
		assertEquals(java.util.Arrays.asList("1.01 0 0 0.99 0 0", "10 20"), data);
	}

	@Test
	void aBadAffineNamesTheTile() throws Exception {
		final TileSpecCollection c = specs("[{\"className\": \"mpicbg.trakem2.transform.AffineModel2D\", " +
			"\"dataString\": \"1 0 0 1 x 0\"}]");
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> TilePlacementSpec.of(c.tiles().get(
			0), c.shared(), "s.json"));
		assertTrue(e.getMessage().startsWith("s.json: tile t: mpicbg.trakem2.transform.AffineModel2D dataString field 5"),
			e.getMessage());
	}
}
