package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;
import org.overlaplens.io.LensCalibrationFile;
import org.overlaplens.model.FieldError;
import org.overlaplens.model.LensPrior;
import org.overlaplens.synth.CalibrationField;

/** --prior FILE's three kinds, mapped onto the tiles as synth --distortion maps a calibration. */
class PriorFileTest {

	static final Path CALIBRATIONS = Paths.get("..", "shared", "data", "render-lens-calibrations", "calibrations.json");

	@Test
	void aRenderCalibrationOnBinnedTilesIsSynthsField(@TempDir final Path dir) throws Exception {
		assumeTrue(Files.isRegularFile(CALIBRATIONS), "../shared's calibrations are absent");
		final LensPrior p = PriorFile.read(CALIBRATIONS + "#3");
		assertEquals("render", p.kind);
		final LensPrior.Mapped m = p.onTile(640, 540);
		final LensCalibrationFile.Calibration c = LensCalibrationFile.select(CALIBRATIONS + "#3");
		final CalibrationField truth = SynthPipeline.field(c.transform, 640, 540);
		assertTrue(FieldError.of(m.polynomial, truth, 640, 540).max < 1e-6, "the same field modulo affine");
		// the same calibration as a TrakEM2 data string file
		final Path text = dir.resolve("lens.txt");
		Files.write(text, c.dataString.getBytes("UTF-8"));
		final LensPrior t = PriorFile.read(text.toString());
		assertEquals("trakem2", t.kind);
		assertTrue(FieldError.of(t.onTile(640, 540).polynomial, truth, 640, 540).max < 1e-6);
	}

	@Test
	void aFrameThatDoesNotFitTheTilesIsRefusedInOneLine() {
		assumeTrue(Files.isRegularFile(CALIBRATIONS), "../shared's calibrations are absent");
		final LensPrior p = PriorFile.read(CALIBRATIONS.toString());
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> p.onTile(640, 640));
		assertTrue(e.getMessage().startsWith(CALIBRATIONS + ": the prior's 2560x2160 frame does not fit the 640x640"),
			e.getMessage());
		assertTrue(!e.getMessage().contains("\n"));
	}

	@Test
	void anEarlierResultJsonAndBadFiles(@TempDir final Path dir) throws Exception {
		final Path r = dir.resolve("result.json");
		Files.write(r, ("{\"model\": {\"type\": \"division\", \"K\": 1e-8, \"center\": [320, 270], " +
			"\"tile_size\": [640, 540]}}").getBytes("UTF-8"));
		final LensPrior p = PriorFile.read(r.toString());
		assertEquals("result", p.kind);
		assertTrue(p.onTile(640, 540).approximationMax < 0.01, "a division model by a degree-7 polynomial");
		final Path bad = dir.resolve("bad.txt");
		Files.write(bad, "not a lens".getBytes("UTF-8"));
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> PriorFile.read(bad.toString()));
		assertTrue(e.getMessage().startsWith(bad + ": neither a result.json"), e.getMessage());
		assertThrows(OverlapLensException.class, () -> PriorFile.read(dir.resolve("missing.json").toString()));
	}
}
