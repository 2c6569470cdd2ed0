package org.overlaplens.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.List;

import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;
import org.overlaplens.trakem2.NonLinearTransform;

class LensCalibrationFileTest {

	static final Path CALIBRATIONS = Paths.get("..", "shared", "data", "render-lens-calibrations", "calibrations.json");

	/** A degree-1 data string (L = 3) of a 100 x 80 frame: x_u = x + 0.01 ... enough to parse. */
	static String data(final double b) {
		return new NonLinearTransform(1, new double[][] { { b, 0 }, { 0, b }, { 0, 0 } }, new double[] { 0, 0, 0 },
			new double[] { 1, 1, 0 }, 100, 80).format();
	}

	@Test
	void findsEveryCalibrationInDocumentOrderWithTheNearestId(@TempDir final Path dir) throws Exception {
		final Path f = dir.resolve("c.json");
		Files.write(f, ("{\"calibrations\": [{\"content\": {\"id\": \"first\", \"specList\": [" +
			"{\"className\": \"mpicbg.trakem2.transform.NonLinearCoordinateTransform\", \"dataString\": \"" + data(1) + "\"}," +
			"{\"className\": \"mpicbg.trakem2.transform.AffineModel2D\", \"dataString\": \"1 0 0 1 0 0\"}]}}," +
			"{\"className\": \"lenscorrection.NonLinearTransform\", \"dataString\": \"" + data(2) + "\"}]}")
			.getBytes(StandardCharsets.UTF_8));
		final List<LensCalibrationFile.Calibration> all = LensCalibrationFile.read(f);
		assertEquals(2, all.size());
		assertEquals("first", all.get(0).id);
		assertEquals(null, all.get(1).id);
		assertEquals(1, all.get(1).index);
		assertEquals(NonLinearTransform.CLASS_NAME, all.get(1).className);
		assertEquals(NonLinearTransform.parse(data(2)), all.get(1).transform);
		assertEquals(data(2), LensCalibrationFile.select(f + "#1").dataString);
		assertEquals(data(1), LensCalibrationFile.select(f.toString()).dataString);
	}

	@Test
	void badIndexOrNoCalibrationIsOneLineNamingTheFile(@TempDir final Path dir) throws Exception {
		final Path f = dir.resolve("c.json");
		Files.write(f, ("[{\"className\": \"lenscorrection.NonLinearTransform\", \"dataString\": \"" + data(1) + "\"}]")
			.getBytes(StandardCharsets.UTF_8));
		final OverlapLensException high = assertThrows(OverlapLensException.class, () -> LensCalibrationFile.select(f + "#1"));
		assertTrue(high.getMessage().startsWith("--distortion") && high.getMessage().contains("holds 1 calibration (#0..0)"),
			high.getMessage());
		assertEquals(OverlapLensException.Kind.BAD_OPTION, high.kind());
		assertTrue(assertThrows(OverlapLensException.class, () -> LensCalibrationFile.select(f + "#x")).getMessage()
			.contains("integer index"));
		final Path none = dir.resolve("none.json");
		Files.write(none, "{\"className\": \"mpicbg.trakem2.transform.AffineModel2D\", \"dataString\": \"1 0 0 1 0 0\"}"
			.getBytes(StandardCharsets.UTF_8));
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> LensCalibrationFile.read(none));
		assertTrue(e.getMessage().contains(none.toString()) && e.getMessage().contains("holds no"), e.getMessage());
		final Path bad = dir.resolve("bad.json");
		Files.write(bad, "[{\"className\": \"lenscorrection.NonLinearTransform\", \"dataString\": \"5 21 1 \"}]"
			.getBytes(StandardCharsets.UTF_8));
		assertTrue(assertThrows(OverlapLensException.class, () -> LensCalibrationFile.read(bad)).getMessage().contains(
			"calibration #0"));
	}

	@Test
	void readsRendersFortyTwoProductionCalibrations() {
		Assumptions.assumeTrue(Files.isRegularFile(CALIBRATIONS), CALIBRATIONS + " is absent (../shared); skipped");
		final List<LensCalibrationFile.Calibration> all = LensCalibrationFile.read(CALIBRATIONS);
		assertEquals(42, all.size());
		for (final LensCalibrationFile.Calibration c : all) {
			assertEquals(NonLinearTransform.MPICBG_CLASS_NAME, c.className);
			assertEquals(5, c.transform.degree());
			assertEquals(2560, c.transform.width());
			assertEquals(2160, c.transform.height());
			assertTrue(c.id.contains("temca"), c.id);
		}
	}
}
