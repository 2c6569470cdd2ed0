package org.overlaplens.testmontage;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.io.LensCalibrationFile;
import org.overlaplens.pipeline.SynthPipeline;
import org.overlaplens.synth.CalibrationField;
import org.overlaplens.model.FieldError;
import org.overlaplens.trakem2.NonLinearTransformFit;

/** The whole-tile benchmark on two real calibrations, one geometry, small tiles (issue 15 item 1). */
class BenchFieldsTest {

	static final int TILE = 256;

	@Test
	void measuresTheFieldErrorOfTwoCalibrationsOnOneGeometry(@TempDir final Path dir) throws Exception {
		Assumptions.assumeTrue(Files.isRegularFile(BenchFields.CALIBRATIONS), BenchFields.CALIBRATIONS +
			" is absent (the real lens calibrations of ../shared); skipped");
		final List<LensCalibrationFile.Calibration> fields = BenchFields.distinct(LensCalibrationFile.read(
			BenchFields.CALIBRATIONS));
		assertEquals(15, fields.size(), "42 calibrations, 15 distinct data strings");
		final List<BenchFields.Outcome> outcomes = new ArrayList<>();
		for (final LensCalibrationFile.Calibration c : fields.subList(0, 2)) {
			final CalibrationField field = SynthPipeline.field(c.transform, TILE, TILE);
			// no correction: the error is the field's non-affine rms, which is also the plain rms of |x_u - x|
			// over the grid, as nothing affine is left in the field
			double s = 0;
			final double[][] grid = FieldError.grid(TILE, TILE, FieldError.GRID);
			final double[] out = new double[2];
			for (final double[] p : grid) {
				field.apply(p[0], p[1], out);
				s += (out[0] - p[0]) * (out[0] - p[0]) + (out[1] - p[1]) * (out[1] - p[1]);
			}
			final FieldError none = FieldError.of(BenchFields.identity(), field, TILE, TILE);
			assertEquals(Math.sqrt(s / grid.length), none.rms, 1e-9 * none.rms);
			assertTrue(none.rms > 0.1, c.id + ": real calibrations bend a 256 px tile by tenths of a px: " + none.rms);
			// a correction that is the truth, written as TrakEM2 writes it, is ~0 off; the same plus an affine too
			final NonLinearTransformFit.Result truth = NonLinearTransformFit.fit(field, TILE, TILE, 5);
			assertTrue(FieldError.of(truth.transform, field, TILE, TILE).rms < 1e-3);
			assertTrue(FieldError.of((x, y, o) -> {
				truth.transform.apply(x, y, o);
				o[0] += 3 + 0.001 * x;
				o[1] -= 0.002 * y;
			}, field, TILE, TILE).rms < 1e-3);

			final BenchFields.Outcome o = BenchFields.run(BenchFields.CALIBRATIONS, c, BenchFields.Geometry.GRID_3X3_50, TILE,
				TILE, 1, dir.resolve("run-" + c.index));
			assertNull(o.failure, o.failure);
			assertEquals(none.rms, o.none.rms, 1e-12, "the benchmark's uncorrected error is the field's");
			assertNotNull(o.corrected);
			assertTrue(Double.isFinite(o.corrected.rms) && o.corrected.max >= o.corrected.rms, c.id + ": " + o.corrected.rms);
			assertEquals(c.id, o.id);
			outcomes.add(o);
		}
		final String row = BenchFields.summary(BenchFields.Geometry.GRID_3X3_50, outcomes);
		assertTrue(row.startsWith("| 3x3-50 | 2 | "), row);
		assertTrue(row.matches(".* of 2 \\| 0 \\| [0-2] \\|"), row);
		assertTrue(Files.notExists(dir.resolve("run-0")), "each run cleans up after itself");
	}

	/**
	 * The same benchmark through the tests' independent renderer (its own specimen, interpolation, noise and
	 * writers; only the field is shared): a 3x3 with 50% overlap pins a real field, so the written correction
	 * must beat no correction over the whole tile.
	 */
	@Test
	void theSecondRendererGivesMontagesTheEstimateCorrects(@TempDir final Path dir) throws Exception {
		Assumptions.assumeTrue(Files.isRegularFile(BenchFields.CALIBRATIONS), BenchFields.CALIBRATIONS +
			" is absent (the real lens calibrations of ../shared); skipped");
		final LensCalibrationFile.Calibration c = BenchFields.distinct(LensCalibrationFile.read(BenchFields.CALIBRATIONS))
			.get(1);
		final BenchFields.Outcome o = BenchFields.run(BenchFields.CALIBRATIONS, c, BenchFields.Geometry.GRID_3X3_50, 384,
			384, 1, dir.resolve("run"), true);
		assertNull(o.failure, o.failure);
		final FieldError none = FieldError.of(BenchFields.identity(), SynthPipeline.field(c.transform, 384, 384), 384, 384);
		assertEquals(none.rms, o.none.rms, 1e-12, "the renderer drew the calibration's field");
		assertTrue(o.corrected.rms < 0.5 * o.none.rms, c.id + ": corrected " + o.corrected.rms + " px rms vs none " +
			o.none.rms + " (" + o.model + ")");
	}

	/**
	 * Issue 25 item 3 on real fields: through the method's 2x2 @ 10% and 3x3 @ 20% montages of a real TEMCA
	 * calibration the default run never says "apply" to a correction worse than none over the tile; the
	 * method's own path (division, translated tiles, the defaults before issue 25) makes these tiles
	 * worse than no correction, so this test fails where the defaults are that path with "apply".
	 */
	@Test
	void noRunSaysApplyToACorrectionWorseThanNone(@TempDir final Path dir) throws Exception {
		Assumptions.assumeTrue(Files.isRegularFile(BenchFields.CALIBRATIONS), BenchFields.CALIBRATIONS +
			" is absent (the real lens calibrations of ../shared); skipped");
		final LensCalibrationFile.Calibration c = BenchFields.distinct(LensCalibrationFile.read(BenchFields.CALIBRATIONS))
			.get(2);
		int worse = 0;
		for (final BenchFields.Geometry g : new BenchFields.Geometry[] { BenchFields.Geometry.REPORT_2X2,
			BenchFields.Geometry.GRID_3X3_20 })
			for (final String[] args : new String[][] { {}, { "--model", "division", "--tile-model", "translation" } }) {
				final BenchFields.Outcome o = BenchFields.run(BenchFields.CALIBRATIONS, c, g, 640, 540, 1, dir.resolve(g.label +
					args.length), false, args);
				System.out.println("BenchFieldsTest " + g.label + " " + String.join(" ", args) + ": none " + o.none.rms +
					", corrected " + (o.corrected == null ? o.failure : o.corrected.rms + " (" + o.model + ")"));
				assertNull(o.failure, o.failure);
				if (args.length > 0) {
					if (o.worse()) worse++;
					continue;
				}
				// (at 640 px the 2x2's cubic is not pinned: the defaults keep division as the best pinned, and must say so)
				assertFalse(o.appliedWorse(), g.label + ": " + o.model + ", " + o.corrected.rms + " px rms against " + o.none
					.rms + " without correction");
			}
		assertTrue(worse > 0, "the method's path makes some of these tiles worse (else this test could not fail)");
	}
}
