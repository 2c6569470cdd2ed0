package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;
import org.overlaplens.fit.LensFit;
import org.overlaplens.util.Json;
import org.overlaplens.io.MatchesCsv;
import org.overlaplens.synth.MontageTruth;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2ProjectReader;

/** estimate end to end on a synthetic 2x2 montage (the report's Table 1 geometry at 2048 px) with known truth. */
class EstimatePipelineTest {

	@TempDir
	static Path dir;

	static SynthPipeline.Result montage;

	@BeforeAll
	static void render() {
		final SynthPipeline.Options s = new SynthPipeline.Options();
		s.out = dir.resolve("montage");
		s.offsetError = 4;
		s.seed = 11;
		montage = SynthPipeline.run(s);
	}

	static EstimateOptions options(final String out) {
		final EstimateOptions o = new EstimateOptions();
		o.project = montage.project;
		o.outDir = dir.resolve(out);
		// these tests measure the division fit against a division truth: the method's path, not the defaults' choice
		o.fit = org.overlaplens.fit.FitOptions.reportMethod();
		return o;
	}

	@Test
	void recoversTheKnownDistortionAndOffsets() throws Exception {
		final EstimateResult r = new EstimatePipeline(options("default"), Progress.NONE).run();
		final MontageTruth t = montage.truth;
		final LensFit fit = r.fit();
		assertEquals("division", fit.model.type());
		// At 2048 px with ~3600 matches the standard error of K is ~0.9% (the estimator is at the Cramer-Rao
		// bound; 1% holds for the fit itself, see LensEstimatorTest): within 3 standard errors, and 3%.
		final double seK = fit.modelStandardErrors[0];
		assertTrue(seK < 0.012 * t.k, "standard error of K " + seK);
		assertEquals(t.k, fit.modelValues[0], 3 * seK, "K within 3 standard errors");
		assertEquals(t.k, fit.modelValues[0], 0.03 * t.k, "K within 3%");
		assertEquals(t.centerX, fit.modelValues[1], 0.005 * t.tileWidth, "xc within 0.5% of the tile");
		assertEquals(t.centerY, fit.modelValues[2], 0.005 * t.tileHeight, "yc within 0.5% of the tile");
		final Map<String, double[]> truth = t.offsets();
		final double[] t0 = truth.get(fit.fixedTile);
		for (final String id : fit.tiles) {
			final double[] want = truth.get(id), got = fit.offsets.get(id);
			assertEquals(want[0] - t0[0], got[0], 0.3, "offset x of tile " + id);
			assertEquals(want[1] - t0[1], got[1], 0.3, "offset y of tile " + id);
		}
		assertTrue(fit.after.rms < 0.6 * fit.before.rms, "the correction explains the residual: " + fit.before.rms +
			" -> " + fit.after.rms);

		// the files of docs/cli.md, the corrected project with a NonLinearTransform in every patch
		final Path out = dir.resolve("default");
		for (final String f : new String[] { "result.json", "matches.csv", "corrected.xml", "report.html",
			"patch_stats.csv", "band_regression.csv", "run.json", "figure1_patch_stats.png", "residuals_after.png" })
			assertTrue(Files.isRegularFile(out.resolve(f)), f);
		assertFalse(Files.exists(out.resolve("error.txt")));
		@SuppressWarnings("unchecked")
		final Map<String, Object> json = (Map<String, Object>) Json.parse(new String(Files.readAllBytes(out.resolve(
			"result.json")), "UTF-8"));
		assertFalse(json.toString().contains("seconds"), "no timings in result.json");
		@SuppressWarnings("unchecked")
		final Map<String, Object> nlt = (Map<String, Object>) json.get("nonlinear_transform");
		assertEquals("lenscorrection.NonLinearTransform", nlt.get("class"));
		assertTrue((Double) nlt.get("max_fit_error_px") < 0.01);
		final List<TrakEM2Patch> patches = TrakEM2ProjectReader.read(out.resolve("corrected.xml")).patches();
		for (final TrakEM2Patch p : patches) {
			assertEquals(nlt.get("data"), p.transforms.get(0).data, "patch " + p.oid);
			assertTrue(Files.isRegularFile(p.imagePath), "corrected.xml (in another folder) finds " + p.imagePath);
		}
		assertEquals(((Map<?, ?>) json.get("matches")).get("total"), (double) MatchesCsv.read(out.resolve(
			"matches.csv")).size());
		final String html = new String(Files.readAllBytes(out.resolve("report.html")), "UTF-8");
		for (final String s : new String[] { "Table 2", "sha256", "data:image/png;base64", "Reproduce", "Warnings" })
			assertTrue(html.contains(s), "report has " + s);
	}

	@Test
	void recoversTheDistortionWithRealEmTexture() {
		final Path texture = java.nio.file.Paths.get("..", "shared", "data", "isbi2012-sstem");
		org.junit.jupiter.api.Assumptions.assumeTrue(Files.isDirectory(texture),
			"../shared/data/isbi2012-sstem is absent (a user's clone): skipping the real-EM-texture check");
		final SynthPipeline.Options s = new SynthPipeline.Options();
		s.out = dir.resolve("textured");
		s.offsetError = 4;
		s.seed = 5;
		s.texture = texture;
		final SynthPipeline.Result m = SynthPipeline.run(s);
		final EstimateOptions o = new EstimateOptions();
		o.project = m.project;
		o.outDir = dir.resolve("textured-estimate");
		o.fit = org.overlaplens.fit.FitOptions.reportMethod();
		final LensFit fit = new EstimatePipeline(o, Progress.NONE).run().fit();
		final double seK = fit.modelStandardErrors[0];
		assertEquals(m.truth.k, fit.modelValues[0], Math.min(3 * seK, 0.03 * m.truth.k), "K from real EM texture");
		assertEquals(m.truth.centerX, fit.modelValues[1], 0.005 * m.truth.tileWidth);
		assertEquals(m.truth.centerY, fit.modelValues[2], 0.005 * m.truth.tileHeight);
	}

	@Test
	void warnsWhenTilesAreRotatedRelativeToEachOtherUnderTheTranslationModel() {
		final double c = Math.cos(0.01), sn = Math.sin(0.01);
		final org.overlaplens.match.TileGeometry a = new org.overlaplens.match.TileGeometry("a", 100, 100, new double[] {
			c, sn, -sn, c, 0, 0 }), same = new org.overlaplens.match.TileGeometry("b", 100, 100, new double[] { c, sn, -sn,
				c, 90, 1 }), other = org.overlaplens.match.TileGeometry.translated("c", 100, 100, 0, 90);
		assertTrue(EstimatePipeline.linearPartWarnings(java.util.Arrays.asList(a, same), org.overlaplens.model.TilePlacement.TRANSLATION).isEmpty(),
			"a layer rotated as a whole is fine");
		final List<String> w = EstimatePipeline.linearPartWarnings(java.util.Arrays.asList(a, same, other), org.overlaplens.model.TilePlacement.TRANSLATION);
		assertEquals(1, w.size());
		assertTrue(w.get(0).contains("patch c is rotated or scaled"), w.get(0));
		assertTrue(EstimatePipeline.linearPartWarnings(java.util.Arrays.asList(a, other), org.overlaplens.model.TilePlacement.RIGID).isEmpty());
	}

	@Test
	void sameAnswerForAnyThreadCount() throws Exception {
		final EstimateOptions one = options("threads1"), two = options("threads2");
		one.threads = 1;
		two.threads = 2;
		new EstimatePipeline(one, Progress.NONE).run();
		new EstimatePipeline(two, Progress.NONE).run();
		for (final String f : new String[] { "result.json", "corrected.xml", "matches.csv" })
			assertTrue(java.util.Arrays.equals(Files.readAllBytes(one.outDir.resolve(f)), Files.readAllBytes(two.outDir
				.resolve(f))), f + " identical for 1 and 2 threads");
	}

	@Test
	void paperObjectiveWithTheOffsetSweepWritesTheHeatmaps() throws Exception {
		final EstimateOptions o = options("paper");
		o.tiles = new int[] { 0, 1 };
		o.fit.objective = org.overlaplens.fit.Objective.PAPER;
		o.fit.regularizer = org.overlaplens.fit.Regularizer.R2;
		o.sweepDx = SweepRange.parse("--sweep-dx", "-4:4:2");
		o.sweepDy = SweepRange.parse("--sweep-dy", "-2:2:2");
		final EstimateResult r = new EstimatePipeline(o, Progress.NONE).run();
		assertEquals("paper", r.fit().objective);
		final List<String> lines = Files.readAllLines(o.outDir.resolve("sweep.csv"));
		assertEquals(1 + 5 * 3, lines.size(), "header + 15 cells");
		assertTrue(Files.isRegularFile(o.outDir.resolve("sweep.png")));
		assertFalse(Files.exists(o.outDir.resolve("patch_stats.csv")), "two tiles have no 4-way overlap");
		// the same folder again without the sweep: no sweep.csv of the earlier run beside the new result
		o.sweepDx = null;
		o.sweepDy = null;
		new EstimatePipeline(o, Progress.NONE).run();
		assertFalse(Files.exists(o.outDir.resolve("sweep.csv")), "stale sweep.csv removed");
		assertFalse(Files.exists(o.outDir.resolve("sweep.png")), "stale sweep.png removed");
	}

	/**
	 * issue 27: a re-run refused after reading the project (--tiles out of range) changes nothing; one that fails
	 * after it started its work (stopped during SIFT) leaves every earlier output byte-identical and says why in
	 * error.txt; the next run replaces both.
	 */
	@Test
	void aFailedRunLeavesTheEarlierOutputs() throws Exception {
		final EstimateOptions o = options("failed");
		new EstimatePipeline(options("failed"), Progress.NONE).run();
		final Map<String, String> before = OutputFolderTest.hashes(o.outDir);
		assertTrue(before.containsKey("result.json") && before.containsKey("render_transform.json"), before.toString());
		o.tiles = new int[] { 0, 9 };
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> new EstimatePipeline(o,
			Progress.NONE).run());
		assertTrue(e.getMessage().contains("--tiles index 9 is out of range"), e.getMessage());
		assertEquals(before, OutputFolderTest.hashes(o.outDir), "refused before the folder is touched");
		o.tiles = null;
		final Progress stop = new Progress() {

			boolean started;

			@Override
			public void stage(final String stage, final String message) {
				if (stage.equals("features")) started = true;
			}

			@Override
			public boolean cancelled() {
				return started;
			}
		};
		final OverlapLensException c = assertThrows(OverlapLensException.class, () -> new EstimatePipeline(o, stop)
			.run());
		assertEquals(OverlapLensException.Kind.CANCELLED, c.kind());
		final Map<String, String> after = OutputFolderTest.hashes(o.outDir);
		assertTrue(new String(Files.readAllBytes(o.outDir.resolve("error.txt")), "UTF-8").startsWith("estimate failed: "));
		after.remove("error.txt");
		after.remove(OutputFolder.MANIFEST);
		before.remove(OutputFolder.MANIFEST);
		assertEquals(before, after, "every earlier output byte-identical");
		new EstimatePipeline(o, Progress.NONE).run();
		assertFalse(Files.exists(o.outDir.resolve("error.txt")));
		final Map<String, String> again = OutputFolderTest.hashes(o.outDir);
		again.remove(OutputFolder.MANIFEST);
		again.remove("run.json");
		before.remove("run.json");
		assertEquals(before, again, "the same run again: the same outputs");
	}

	@Test
	void twoPatchesOfOneImageAreRefusedNamingBoth() throws Exception {
		// issue 13: one image referenced by two patches at one place was fitted (K = -1.5e-6, exit 0)
		final String xml = new String(Files.readAllBytes(montage.project), "UTF-8");
		final String first = montage.tiles.get(0).getFileName().toString(), second = montage.tiles.get(1).getFileName()
			.toString();
		// the second patch shows the first one's image at the first one's place
		final int p1 = xml.lastIndexOf("<t2_patch", xml.indexOf("file_path=\"" + first + "\"")), p2 = xml.lastIndexOf(
			"<t2_patch", xml.indexOf("file_path=\"" + second + "\""));
		final java.util.regex.Pattern tr = java.util.regex.Pattern.compile("transform=\"[^\"]*\"");
		final java.util.regex.Matcher m1 = tr.matcher(xml), m2 = tr.matcher(xml);
		assertTrue(m1.find(p1) && m2.find(p2));
		final String second2 = xml.substring(p2, xml.indexOf('>', p2)).replace(m2.group(), m1.group()).replace(
			"file_path=\"" + second + "\"", "file_path=\"./" + first + "\"");
		final Path dup = montage.folder.resolve("duplicate.xml");
		Files.write(dup, (xml.substring(0, p2) + second2 + xml.substring(xml.indexOf('>', p2))).getBytes("UTF-8"));
		final EstimateOptions o = options("duplicate");
		o.project = dup;
		final org.overlaplens.OverlapLensException e = org.junit.jupiter.api.Assertions.assertThrows(
			org.overlaplens.OverlapLensException.class, () -> new EstimatePipeline(o, Progress.NONE).run());
		assertTrue(e.getMessage().matches(".*patches \\S+ \\(.*\\) and \\S+ \\(.*\\) show the same image " + first +
			": .*"), e.getMessage());
		assertFalse(Files.exists(o.outDir.resolve("corrected.xml")));
	}

	@Test
	void aFitErrorNamesTheProjectAndHintsAtTheOverlapsOnlyWhenTheFitDidNotConverge() {
		final Path project = Path.of("p.xml");
		final List<org.overlaplens.match.Overlap> overlaps = org.overlaplens.match.OverlapFinder.pairs(java.util.Arrays
			.asList(org.overlaplens.match.TileGeometry.translated("a", 100, 100, 0, 0), org.overlaplens.match.TileGeometry
				.translated("b", 100, 100, 90, 0)), 16);
		final org.overlaplens.OverlapLensException option = org.overlaplens.OverlapLensException.badOption(
			"--model auto needs the reprojection objective");
		assertTrue(option == EstimatePipeline.fitError(option, project, overlaps), "an option error stays as it is");
		final org.overlaplens.OverlapLensException slow = EstimatePipeline.fitError(new org.overlaplens
			.OverlapLensException(org.overlaplens.OverlapLensException.Kind.NOT_CONVERGED, "the division fit did not " +
				"converge"), project, overlaps);
		assertTrue(slow.getMessage().startsWith("p.xml: the division fit did not converge; the overlaps of the chosen " +
			"tiles (largest 10 x 100 px) may be too small"), slow.getMessage());
		assertEquals(org.overlaplens.OverlapLensException.Kind.NOT_CONVERGED, slow.kind());
		// a tile named after the word is no convergence problem (the message was matched before)
		final org.overlaplens.OverlapLensException few = EstimatePipeline.fitError(new org.overlaplens
			.OverlapLensException("too few matches to place tile 'converge-2'"), project, overlaps);
		assertEquals("p.xml: too few matches to place tile 'converge-2'", few.getMessage());
	}

	/** The montage's project with every patch's o_width/o_height (and width/height) set to {@code w} x {@code h}. */
	private static Path resized(final String name, final int w, final int h) throws Exception {
		final String xml = new String(Files.readAllBytes(montage.project), "UTF-8").replaceAll("o_width=\"\\d+\"",
			"o_width=\"" + w + "\"").replaceAll("o_height=\"\\d+\"", "o_height=\"" + h + "\"").replaceAll(
				"(\\s)width=\"[0-9.]+\"", "$1width=\"" + w + ".0\"").replaceAll("(\\s)height=\"[0-9.]+\"", "$1height=\"" + h +
					".0\"");
		final Path p = montage.folder.resolve(name);
		Files.write(p, xml.getBytes("UTF-8"));
		return p;
	}

	@Test
	void tinyTilesAreRefusedAsTooSmallForSiftNotBlamedOnAnOptionNeverGiven() throws Exception {
		// the hunt: 1 x 1 and 65535 x 1 px tiles were told "--offset-tolerance 50 px is more than half the tile"
		for (final int[] size : new int[][] { { 1, 1 }, { 65535, 1 } }) {
			final EstimateOptions o = options("tiny");
			o.project = resized("tiny.xml", size[0], size[1]);
			final String m = org.junit.jupiter.api.Assertions.assertThrows(org.overlaplens.OverlapLensException.class,
				() -> new EstimatePipeline(o, Progress.NONE).run()).getMessage();
			assertTrue(m.matches(".*tiny\\.xml: patch \\S+ is " + size[0] + " x " + size[1] + " px; SIFT needs tiles of " +
				"at least 32 px a side"), m);
		}
		// an option the user gave is named; the default is said to be one
		final EstimateOptions small = options("small");
		small.project = resized("small.xml", 80, 80);
		final String m = org.junit.jupiter.api.Assertions.assertThrows(org.overlaplens.OverlapLensException.class,
			() -> new EstimatePipeline(small, Progress.NONE).run()).getMessage();
		assertTrue(m.startsWith("--offset-tolerance 50 px (the default) is more than half the 80 x 80 px tile; give " +
			"--offset-tolerance 40 or less"), m);
	}

	@Test
	void wrongSizesOnEveryPatchAreNamedAsSuchNotAsTilesThatDoNotOverlap() throws Exception {
		// the hunt: o_width/o_height wrong on every patch gave "the chosen tiles do not overlap"
		final EstimateOptions o = options("wrongsize");
		o.project = resized("wrongsize.xml", 1000, 1000);
		final String m = org.junit.jupiter.api.Assertions.assertThrows(org.overlaplens.OverlapLensException.class,
			() -> new EstimatePipeline(o, Progress.NONE).run()).getMessage();
		assertTrue(m.contains("is 2048 x 2048 px but the project says o_width x o_height = 1000 x 1000"), m);
	}

	@Test
	void aFoldingSmoothFieldOnTwoTilesIsNamedAndSaysWhy() {
		// the hunt: --model smooth on 2 tiles said "refusing the fitted model: polynomial model folds", nothing of why
		final SynthPipeline.Options s = new SynthPipeline.Options();
		s.out = dir.resolve("two");
		s.tile = 1024;
		s.columns = 2;
		s.rows = 1;
		s.seed = 3;
		final Path two = SynthPipeline.run(s).project;
		for (final org.overlaplens.fit.ModelChoice c : new org.overlaplens.fit.ModelChoice[] {
			org.overlaplens.fit.ModelChoice.SMOOTH, org.overlaplens.fit.ModelChoice.POLYNOMIAL }) {
			final EstimateOptions o = options("two-" + c);
			o.project = two;
			o.fit.model = c;
			final String m = org.junit.jupiter.api.Assertions.assertThrows(org.overlaplens.OverlapLensException.class,
				() -> new EstimatePipeline(o, Progress.NONE).run()).getMessage();
			assertTrue(m.contains("refusing the fitted " + (c == org.overlaplens.fit.ModelChoice.SMOOTH ? "smooth field" :
				"polynomial model") + ": it folds inside the tile"), m);
			assertTrue(m.contains("here on 2 of the tile's 4 sides") && m.contains("--model division or auto"), m);
		}
	}

	@Test
	void anUnplacedTileIsExplainedWithoutContradictionOrUselessAdvice() {
		final org.overlaplens.match.TileGeometry a = org.overlaplens.match.TileGeometry.translated("a", 2048, 2048, 0, 0);
		// the hunt: 1% overlap and exact offsets were told to "raise --offset-tolerance"
		final List<org.overlaplens.match.Overlap> narrow = org.overlaplens.match.OverlapFinder.pairs(java.util.Arrays
			.asList(a, org.overlaplens.match.TileGeometry.translated("b", 2048, 2048, 2028, 0)), 16);
		final List<org.overlaplens.match.TranslationEstimate> none = java.util.Collections.singletonList(
			new org.overlaplens.match.TranslationEstimate(0, 0, 0, 0, Double.NaN));
		final String n = EstimatePipeline.unconnected(1, new int[] { 0 }, new int[] { 1 }, none, narrow, java.util.Arrays.asList("a", "b"));
		assertTrue(n.startsWith("its overlaps are at most 20 px wide, too narrow for SIFT"), n);
		assertFalse(n.contains("--offset-tolerance"), n);
		// the hunt: a grating's "46 votes, ... 12 needed" beside "no overlap with reliable matches": 46 agreeing
		// votes of 300 are fewer than a fifth
		final List<org.overlaplens.match.Overlap> wide = org.overlaplens.match.OverlapFinder.pairs(java.util.Arrays
			.asList(a, org.overlaplens.match.TileGeometry.translated("b", 2048, 2048, 1843, 0)), 16);
		final String g = EstimatePipeline.unconnected(1, new int[] { 0 }, new int[] { 1 }, java.util.Collections
			.singletonList(new org.overlaplens.match.TranslationEstimate(3, 1, 300, 46, 1)), wide, java.util.Arrays.asList("a", "b"));
		assertTrue(g.contains("with a: 46 of 300 votes agree; a pair is reliable with at least 12 agreeing and a fifth of " +
			"all its votes"), g);
	}

	@Test
	void aStrayTileIsLeftOutWithAWarningAndRefusedUnderStrict() throws Exception {
		// the hunt: one tile with no overlap aborted the whole run
		final String xml = new String(Files.readAllBytes(montage.project), "UTF-8");
		final String first = montage.tiles.get(0).getFileName().toString();
		Files.copy(montage.tiles.get(0), montage.folder.resolve("stray.tif"));
		final int p0 = xml.lastIndexOf("<t2_patch", xml.indexOf("file_path=\"" + first + "\""));
		final int end = xml.indexOf("</t2_patch>", p0) + "</t2_patch>".length();
		final String stray = xml.substring(p0, end).replaceFirst("oid=\"\\d+\"", "oid=\"9999\"").replaceFirst(
			"transform=\"[^\"]*\"", "transform=\"matrix(1.0,0.0,0.0,1.0,50000.0,50000.0)\"").replace("file_path=\"" +
				first + "\"", "file_path=\"stray.tif\"");
		final Path p = montage.folder.resolve("stray.xml");
		Files.write(p, (xml.substring(0, end) + "\n" + stray + xml.substring(end)).getBytes("UTF-8"));
		final EstimateOptions strict = options("stray-strict");
		strict.project = p;
		strict.strict = true;
		final String m = org.junit.jupiter.api.Assertions.assertThrows(org.overlaplens.OverlapLensException.class,
			() -> new EstimatePipeline(strict, Progress.NONE).run()).getMessage();
		assertTrue(m.matches(".*stray\\.xml: tile 9999 \\(.*, index 1\\) of layer z=0 overlaps no other tile; .*"), m);
		final EstimateOptions lenient = options("stray");
		lenient.project = p;
		final List<String> warnings = new java.util.ArrayList<>();
		final EstimateResult r = new EstimatePipeline(lenient, (stage, message) -> {
			if (stage.equals("warning")) warnings.add(message);
		}).run();
		assertEquals(4, r.fit().tiles.size(), r.fit().tiles.toString());
		assertTrue(warnings.get(0).startsWith("tile 9999 (") && warnings.get(0).contains("overlaps no other tile: left " +
			"out of the estimate"), warnings.toString());
		final String result = new String(Files.readAllBytes(lenient.outDir.resolve("result.json")), "UTF-8");
		assertTrue(result.contains("tile 9999 ("), "the warning is in result.json");
	}

	@Test
	void thePaperObjectiveHeldAtWrongOffsetsIsCalledDegenerateNotNoDistortion() throws Exception {
		// the hunt: --objective paper gave K = -1.3e-11 +- 5.1e-11 for a true 2.88e-9 and "no_distortion - leave
		// the project as it is"; here (offsets 4 px off) K = -1.8e-12 and rms 0.649 -> 0.661 px, where the
		// default objective finds the distortion (recoversTheKnownDistortionAndOffsets)
		final EstimateOptions o = options("paper-degenerate");
		o.fit.objective = org.overlaplens.fit.Objective.PAPER;
		final EstimateResult r = new EstimatePipeline(o, Progress.NONE).run();
		final org.overlaplens.fit.Verdict v = org.overlaplens.fit.Verdict.of(r.fit());
		assertEquals(org.overlaplens.fit.Verdict.Decision.INSUFFICIENT_DATA, v.decision, v.summary());
		assertTrue(v.summary().contains("the paper objective is degenerate here, not the lens absent"), v.summary());
		assertTrue(v.nextStep.startsWith("fit with --objective reprojection"), v.nextStep);
		final String json = new String(Files.readAllBytes(o.outDir.resolve("result.json")), "UTF-8");
		assertTrue(json.contains("\"insufficient_data\"") && json.contains("degenerate here"), "result.json's verdict");
	}
}
