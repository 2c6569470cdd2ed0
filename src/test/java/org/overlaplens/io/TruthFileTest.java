package org.overlaplens.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;
import org.overlaplens.synth.MontageTruth;
import org.overlaplens.util.AtomicFiles;

class TruthFileTest {

	private static MontageTruth sample() {
		return new MontageTruth(2.0e-11 * 36, 1065.0, 983.04, 2048, 2048, 2, 2, 16, 2, 0.025, 3.5, 123456789L, null, Arrays
			.asList(new MontageTruth.TileTruth("5", "tile_r0_c0", "tile_r0_c0.tif", 0, 0, 0, 0, 0, 0), new MontageTruth.TileTruth("6",
				"tile_r0_c1", "tile_r0_c1.tif", 0, 1, 1846.9666666666667, -1.6833333333333333, 1848.1, -3.25)));
	}

	@Test
	void writingWhatWasReadGivesTheSameBytes(@TempDir final Path dir) throws Exception {
		final Path file = dir.resolve("truth.json"), again = dir.resolve("again.json");
		AtomicFiles.write(file, TruthFile.encode(sample()));
		final MontageTruth back = TruthFile.read(file);
		assertEquals(1846.9666666666667, back.tile("6").x);
		assertEquals("2x2", back.layout());
		AtomicFiles.write(again, TruthFile.encode(back));
		assertArrayEquals(Files.readAllBytes(file), Files.readAllBytes(again));
		assertTrue(new String(Files.readAllBytes(file), StandardCharsets.UTF_8).startsWith(
			"{\n  \"generator\": \"overlap-lens synth\",\n  \"model\": {\n    \"type\": \"division\",\n"));
	}

	@Test
	void malformedTruthIsRefusedNamingTheFile(@TempDir final Path dir) throws Exception {
		final Path file = dir.resolve("truth.json");
		Files.write(file, "{\"model\": {\"type\": \"division\"}}".getBytes(StandardCharsets.UTF_8));
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> TruthFile.read(file));
		assertTrue(e.getMessage().startsWith(file.toString()), e.getMessage());
		Files.write(file, "not json".getBytes(StandardCharsets.UTF_8));
		final OverlapLensException j = assertThrows(OverlapLensException.class, () -> TruthFile.read(file));
		assertTrue(j.getMessage().startsWith(file.toString()) && j.getMessage().contains("not valid JSON: line 1"), j
			.getMessage());
		Files.write(file, "[1]".getBytes(StandardCharsets.UTF_8));
		assertTrue(assertThrows(OverlapLensException.class, () -> TruthFile.read(file)).getMessage().contains(
			"must hold a JSON object"));
		assertTrue(assertThrows(OverlapLensException.class, () -> TruthFile.read(dir.resolve("none.json"))).getMessage()
			.contains("cannot read"));
	}
}
