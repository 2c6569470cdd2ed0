package org.overlaplens.synth;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.overlaplens.OverlapLensException;
import org.overlaplens.util.Json;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.model.ModelJson;

class MontageTruthTest {

	static MontageTruth sample(final String texture) {
		return new MontageTruth(2.0e-11 * 36, 1065.0, 983.04, 2048, 2048, 2, 2, 16, 2, 0.025, 3.5, 123456789L, texture,
			Arrays.asList(new MontageTruth.TileTruth("5", "tile_r0_c0", "tile_r0_c0.tif", 0, 0, 0, 0, 0, 0),
				new MontageTruth.TileTruth("6", "tile_r0_c1", "tile_r0_c1.tif", 0, 1, 1846.9666666666667, -1.6833333333333333,
					1848.1, -3.25)));
	}

	/** toJson and fromJson are inverses, field by field (io.TruthFile adds the file around them). */
	@Test
	@SuppressWarnings("unchecked")
	void roundTripsThroughItsJsonMap() throws Exception {
		for (final String texture : new String[] { null, "/data/em" }) {
			final MontageTruth t = sample(texture);
			final MontageTruth back = MontageTruth.fromJson((Map<String, Object>) Json.parse(Json.write(t.toJson())), "truth.json");
			assertEquals(t.k, back.k);
			assertEquals(t.centerX, back.centerX);
			assertEquals(t.centerY, back.centerY);
			assertEquals(2048, back.tileWidth);
			assertEquals(2048, back.tileHeight);
			assertEquals("2x2", back.layout());
			assertEquals(16, back.bitDepth);
			assertEquals(2, back.supersampling);
			assertEquals(0.025, back.noise);
			assertEquals(3.5, back.offsetError);
			assertEquals(123456789L, back.seed);
			if (texture == null) assertNull(back.texture);
			else assertEquals(texture, back.texture);
			assertEquals(2, back.tiles().size());
			for (int i = 0; i < 2; i++) {
				final MontageTruth.TileTruth a = t.tiles().get(i), b = back.tiles().get(i);
				assertEquals(a.id, b.id);
				assertEquals(a.title, b.title);
				assertEquals(a.file, b.file);
				assertEquals(a.row, b.row);
				assertEquals(a.column, b.column);
				assertEquals(a.x, b.x);
				assertEquals(a.y, b.y);
				assertEquals(a.xmlX, b.xmlX);
				assertEquals(a.xmlY, b.xmlY);
			}
			assertArrayEquals(new double[] { 1848.1, -3.25 }, back.xmlOffsets().get("6"));
			assertArrayEquals(new double[] { 1846.9666666666667, -1.6833333333333333 }, back.offsets().get("6"));
			assertEquals(Json.write(t.toJson()), Json.write(back.toJson()));
		}
	}

	@Test
	@SuppressWarnings("unchecked")
	void modelObjectIsTheResultJsonSchema() throws Exception {
		final Map<String, Object> m = (Map<String, Object>) Json.parse(Json.write(sample(null).toJson()));
		final Map<String, Object> model = (Map<String, Object>) m.get("model");
		final RadialDivisionModel d = (RadialDivisionModel) ModelJson.fromJson(model, "truth.json");
		assertEquals(7.2e-10, d.k1(), 1e-24);
		assertEquals(1065.0, d.xc());
		assertArrayEquals(new int[] { 2048, 2048 }, ModelJson.tileSize(model, "truth.json"));
		assertTrue(m.containsKey("offsets") && m.containsKey("xml_offsets"));
	}

	@Test
	void aTruthWithoutItsFieldsIsRefused() {
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> MontageTruth.fromJson(
			new java.util.LinkedHashMap<>(), "truth.json"));
		assertTrue(e.getMessage().startsWith("truth.json"), e.getMessage());
	}

	/** A calibration field's description (synth --distortion) survives the round trip; without one there is none. */
	@Test
	@SuppressWarnings("unchecked")
	void keepsTheDistortionObjectOfACalibrationField() throws Exception {
		final MontageTruth plain = sample(null);
		assertNull(plain.distortion());
		assertNull(plain.toJson().get("distortion"));
		final Map<String, Object> d = new java.util.LinkedHashMap<>();
		d.put("source", "calibrations.json");
		d.put("index", 3);
		d.put("data_string", "1 3 1.0 0.0 0.0 1.0 0.0 0.0 0.0 0.0 0.0 1.0 1.0 0.0 100 80 ");
		final MontageTruth t = new MontageTruth(0, 1024, 1024, 2048, 2048, 2, 2, 8, 1, 0.02, 0, 1, null, plain.tiles(), d);
		final Map<String, Object> json = t.toJson();
		assertTrue(((String) json.get("geometry")).contains("C_t"), (String) json.get("geometry"));
		final MontageTruth back = MontageTruth.fromJson((Map<String, Object>) Json.parse(Json.write(json)), "truth.json");
		assertEquals("calibrations.json", back.distortion().get("source"));
		assertEquals(3, ((Number) back.distortion().get("index")).intValue());
		assertEquals(d.get("data_string"), back.distortion().get("data_string"));
		json.put("distortion", "no");
		assertTrue(assertThrows(OverlapLensException.class, () -> MontageTruth.fromJson((Map<String, Object>) Json.parse(
			Json.write(json)), "truth.json")).getMessage().contains("\"distortion\" must be an object"));
	}
}
