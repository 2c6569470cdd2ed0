package org.overlaplens.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;

import java.util.Arrays;
import java.util.HashMap;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.overlaplens.util.Json;

class LensCorrectionSpecTest {

	@Test
	void isRendersLabelledLeafWithTheDataStringUnchanged() throws Exception {
		final String data = "5 21 1.0 2.0 ";
		final TransformSpec s = LensCorrectionSpec.of(data);
		final Map<String, Object> json = s.toJson();
		assertEquals(Arrays.asList("id", "type", "metaData", "className", "dataString"), Arrays.asList(json.keySet()
			.toArray()));
		assertEquals("leaf", json.get("type"));
		assertEquals("mpicbg.trakem2.transform.NonLinearCoordinateTransform", json.get("className"));
		assertEquals(data, json.get("dataString"));
		final Map<String, Object> meta = new HashMap<>();
		meta.put("labels", Arrays.asList("lens"));
		assertEquals(meta, json.get("metaData"));
		// read back as render reads it, and referenced by id
		final TransformSpec back = TransformSpec.parse(Json.parse(Json.write(json)), "f", "t");
		assertEquals(Arrays.asList("lens"), back.labels());
		assertEquals(data, back.dataString());
		assertEquals(LensCorrectionSpec.of(data).id(), back.id());
		assertNotEquals(LensCorrectionSpec.of(data + "0 ").id(), back.id());
	}
}
