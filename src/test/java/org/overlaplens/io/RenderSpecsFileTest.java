package org.overlaplens.io;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.nio.file.Paths;

import org.junit.jupiter.api.Test;
import org.overlaplens.OverlapLensException;

class RenderSpecsFileTest {

	@Test
	void jsonIsToldApartFromAProject() {
		assertTrue(RenderSpecsFile.isJson("  \n[{}]".getBytes(StandardCharsets.UTF_8)));
		assertTrue(RenderSpecsFile.isJson("\uFEFF{\"tileSpecs\": []}".getBytes(StandardCharsets.UTF_8)));
		assertFalse(RenderSpecsFile.isJson("<?xml version=\"1.0\"?>".getBytes(StandardCharsets.UTF_8)));
		assertFalse(RenderSpecsFile.isJson(new byte[] { 0x1f, (byte) 0x8b, 8 }));
		assertFalse(RenderSpecsFile.isJson(new byte[0]));
	}

	@Test
	void badFilesAreOneLineNamingThem() {
		final Path f = Paths.get("specs.json");
		final OverlapLensException json = assertThrows(OverlapLensException.class, () -> RenderSpecsFile.parse(f,
			"[{\"tileId\": ".getBytes(StandardCharsets.UTF_8)));
		assertTrue(json.getMessage().startsWith("specs.json: is not valid JSON: line 1"), json.getMessage());
		final OverlapLensException binary = assertThrows(OverlapLensException.class, () -> RenderSpecsFile.parse(f,
			new byte[] { '[', (byte) 0xff, ']' }));
		assertTrue(binary.getMessage().contains("is not UTF-8 text"), binary.getMessage());
		final OverlapLensException missing = assertThrows(OverlapLensException.class, () -> RenderSpecsFile.read(Paths
			.get("no-such-specs.json")));
		assertTrue(missing.getMessage().startsWith("no-such-specs.json: cannot read"), missing.getMessage());
	}
}
