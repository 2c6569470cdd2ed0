package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.resample.StripResampler;
import org.overlaplens.trakem2.TrakEM2Project;
import org.overlaplens.trakem2.TrakEM2ProjectCreator;
import org.overlaplens.trakem2.TrakEM2ProjectReader;
import org.overlaplens.util.AtomicFiles;

/**
 * Properties of apply (plain, --replace, --append into one folder) and undistort over seeded random small
 * projects and result.json files (1-3 tiles of 40-96 px, a division model that does not fold, any verdict):
 * inputs are never changed, every written project has its own unuid, --append adds a transform where --replace
 * swaps it, undistort keeps every tile's size, and both warn, in the same words, exactly when the verdict is not
 * "apply". 12 cases, a few seconds.
 */
class ApplyUndistortPropertyTest {

	@TempDir
	Path dir;

	private static final String[] VERDICTS = { "apply", "no_distortion", "insufficient_data", null };

	@Test
	void applyAndUndistortKeepTheirPromisesOnRandomProjects() throws Exception {
		for (int c = 0; c < 12; c++) {
			final SplittableRandom rnd = new SplittableRandom(4100 + c);
			final Path d = Files.createDirectories(dir.resolve("case" + c));
			final int n = 1 + rnd.nextInt(3), w = 40 + rnd.nextInt(57), h = 40 + rnd.nextInt(57);
			final List<TrakEM2ProjectCreator.NewPatch> patches = new ArrayList<>();
			for (int t = 0; t < n; t++) {
				final ij.process.ByteProcessor bp = new ij.process.ByteProcessor(w, h);
				for (int i = 0; i < w * h; i++) bp.set(i, rnd.nextInt(256));
				new ij.io.FileSaver(new ij.ImagePlus("t" + t, bp)).saveAsTiff(d.resolve("t" + t + ".tif").toString());
				patches.add(new TrakEM2ProjectCreator.NewPatch("t" + t, "t" + t + ".tif", w, h, 0, 0, 255, t * 0.9 * w,
					0));
			}
			final Path project = d.resolve("in.xml");
			AtomicFiles.write(project, TrakEM2ProjectCreator.encode("p", patches));
			final double r2 = 0.25 * (w * (double) w + h * (double) h);
			final double k = (2 * rnd.nextDouble() - 1) * 0.05 / r2;
			final String verdict = VERDICTS[rnd.nextInt(VERDICTS.length)];
			final Path result = d.resolve("result.json");
			Files.write(result, String.format(Locale.ROOT, "{\"model\": {\"type\": \"division\", \"K\": %s, \"center\": " +
				"[%s, %s], \"tile_size\": [%d, %d]}%s}", k, w * (0.3 + 0.4 * rnd.nextDouble()), h * (0.3 + 0.4 * rnd
					.nextDouble()), w, h, verdict == null ? "" : ", \"verdict\": {\"decision\": \"" + verdict +
						"\", \"reasons\": [], \"next_step\": \"x\"}").getBytes(StandardCharsets.UTF_8));
			final byte[] projectBefore = Files.readAllBytes(project), resultBefore = Files.readAllBytes(result);
			final String label = "case " + c + ": " + n + " tiles " + w + " x " + h + ", K " + k + ", verdict " + verdict;
			final boolean warns = verdict != null && !verdict.equals("apply");

			// apply, then --replace and --append of the corrected project into one folder
			final List<String> applyWarnings = new ArrayList<>();
			final Progress recordWarnings = (stage, message) -> {
				if (stage.equals("warning") && message.contains("verdict")) applyWarnings.add(message);
			};
			final Path once = d.resolve("once.xml"), replaced = d.resolve("replaced.xml"), appended = d.resolve(
				"appended.xml");
			ApplyPipeline.run(ApplyPipelineTest.options(project, result, once), recordWarnings);
			final ApplyPipeline.Options rep = ApplyPipelineTest.options(once, result, replaced), app = ApplyPipelineTest
				.options(once, result, appended);
			rep.replace = true;
			app.append = true;
			ApplyPipeline.run(rep, Progress.NONE);
			ApplyPipeline.run(app, Progress.NONE);
			final TrakEM2Project in = TrakEM2ProjectReader.read(project), p1 = TrakEM2ProjectReader.read(once),
				pr = TrakEM2ProjectReader.read(replaced), pa = TrakEM2ProjectReader.read(appended);
			final Set<String> unuids = new HashSet<>(List.of(in.unuid, p1.unuid, pr.unuid, pa.unuid));
			assertEquals(4, unuids.size(), label + ": every written project has its own unuid");
			for (int t = 0; t < n; t++) {
				assertEquals(1, leaves(p1.patches().get(t).transforms), label);
				assertEquals(1, leaves(pr.patches().get(t).transforms), label + ": --replace swaps");
				assertEquals(2, leaves(pa.patches().get(t).transforms), label + ": --append adds");
			}
			assertEquals(warns ? 1 : 0, applyWarnings.size(), label + " " + applyWarnings);

			// undistort: every tile written at its size, the same warning
			final List<String> undistortWarnings = new ArrayList<>();
			final UndistortPipeline.Summary u = UndistortPipeline.run(UndistortPipelineTest.options(project, result, d.resolve("undistorted"),
				StripResampler.Interpolation.values()[rnd.nextInt(2)], 1), (stage, message) -> {
					if (stage.equals("warning")) undistortWarnings.add(message);
				});
			assertEquals(applyWarnings, undistortWarnings, label + ": the same words");
			assertEquals(n, u.images.size(), label);
			// each image at the size its relinked patch says: the canvas that holds every raw pixel (a few px
			// more or less than the raw tile where the correction stretches or shrinks it)
			final TrakEM2Project up = TrakEM2ProjectReader.read(u.project);
			for (final org.overlaplens.trakem2.TrakEM2Patch p : up.patches()) {
				final ij.ImagePlus imp = ij.IJ.openImage(u.images.get(p.oid).toString());
				assertEquals(p.oWidth, imp.getWidth(), label);
				assertEquals(p.oHeight, imp.getHeight(), label);
				assertTrue(Math.abs(imp.getWidth() - w) <= Math.max(2, w / 4) && Math.abs(imp.getHeight() - h) <= Math
					.max(2, h / 4), label + ": " + imp.getWidth() + " x " + imp.getHeight() + " for a " + w + " x " + h + " tile");
			}
			assertNotEquals(in.unuid, up.unuid, label);
			// inputs untouched
			assertArrayEquals(projectBefore, Files.readAllBytes(project), label);
			assertArrayEquals(resultBefore, Files.readAllBytes(result), label);
			assertTrue(Files.isRegularFile(d.resolve("t0.tif")), label);
		}
	}

	private static int leaves(final List<org.overlaplens.trakem2.CoordinateTransformSpec> cts) {
		int n = 0;
		for (final org.overlaplens.trakem2.CoordinateTransformSpec c : cts) n += c.isList() ? leaves(c.children) : 1;
		return n;
	}
}
