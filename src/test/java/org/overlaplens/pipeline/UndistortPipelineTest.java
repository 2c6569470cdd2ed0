package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;
import org.overlaplens.fit.LensFit;
import org.overlaplens.util.AtomicFiles;
import org.overlaplens.util.Json;
import org.overlaplens.io.RenderSpecsFile;
import org.overlaplens.render.TileSpec;
import org.overlaplens.render.TileSpecCollection;
import org.overlaplens.resample.StripResampler;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2Project;
import org.overlaplens.trakem2.TrakEM2ProjectReader;

/**
 * A 2x2 montage of 768 px tiles with a strong distortion (about 9 px at the corners), estimated through
 * project.xml and through render specs of the same tiles, undistorted, and estimated again.
 */
class UndistortPipelineTest {

	/** undistort's options for {@code input} with {@code model} into {@code out}. */
	static UndistortPipeline.Options options(final Path input, final Path model, final Path out,
		final StripResampler.Interpolation interpolation, final int threads)
	{
		final UndistortPipeline.Options o = new UndistortPipeline.Options();
		o.input = input;
		o.model = model;
		o.out = out;
		o.interpolation = interpolation;
		o.threads = threads;
		return o;
	}

	@TempDir
	static Path dir;

	static SynthPipeline.Result montage;
	static Path specs;
	static EstimateResult viaXml, viaSpecs;

	@BeforeAll
	static void estimate() {
		final SynthPipeline.Options s = new SynthPipeline.Options();
		s.out = dir.resolve("montage");
		s.tile = 768;
		s.k = 6e-8;
		s.offsetError = 3;
		s.seed = 3;
		montage = SynthPipeline.run(s);
		specs = RenderMontage.write(montage.project, dir.resolve("specs").resolve("tiles.json"));
		viaXml = new EstimatePipeline(options(montage.project, "xml"), Progress.NONE).run();
		viaSpecs = new EstimatePipeline(options(specs, "specs"), Progress.NONE).run();
	}

	static EstimateOptions options(final Path project, final String out) {
		final EstimateOptions o = new EstimateOptions();
		o.project = project;
		o.outDir = dir.resolve(out);
		return o;
	}

	@Test
	void renderSpecsGiveTheSameModelAsTheProject() throws Exception {
		assertEquals(viaXml.resultJson().get("model"), viaSpecs.resultJson().get("model"));
		assertEquals(viaXml.resultJson().get("offsets"), viaSpecs.resultJson().get("offsets"));
		assertEquals(montage.truth.k, viaXml.fit().modelValues[0], 0.03 * montage.truth.k);
		// render_transform.json holds corrected.xml's data string
		final String xml = new String(Files.readAllBytes(dir.resolve("xml").resolve("corrected.xml")),
			StandardCharsets.ISO_8859_1);
		@SuppressWarnings("unchecked")
		final Map<String, Object> spec = (Map<String, Object>) Json.parse(new String(Files.readAllBytes(dir.resolve(
			"specs").resolve("render_transform.json")), StandardCharsets.UTF_8));
		assertTrue(xml.contains("data=\"" + spec.get("dataString") + "\""));
		assertEquals("mpicbg.trakem2.transform.NonLinearCoordinateTransform", spec.get("className"));
	}

	@Test
	void theOverlapsOfUndistortedTilesAgreeToTheFitsResidual() {
		final StringWriter log = new StringWriter();
		final UndistortPipeline.Summary u = UndistortPipeline.run(options(montage.project, viaXml.resultFile(), dir.resolve("undistorted"),
			StripResampler.Interpolation.BILINEAR, 1), Progress.lines(new PrintWriter(log, true)));
		assertEquals(4, u.images.size());
		final TrakEM2Project p = TrakEM2ProjectReader.read(u.project);
		assertTrue(Files.isDirectory(u.project.getParent().resolve(p.mipmapsFolder)), "the new mipmaps folder exists");
		for (final TrakEM2Patch patch : p.patches()) {
			assertEquals(dir.resolve("undistorted").resolve(patch.title + ".tif").toAbsolutePath(), patch.imagePath);
			assertFalse(patch.hasCoordinateTransform());
		}
		// measured again on the corrected tiles: no distortion left, and the residual without a correction is
		// the first fit's residual with it
		final LensFit first = viaXml.fit();
		final LensFit again = new EstimatePipeline(options(u.project, "undistorted-estimate"), Progress.NONE).run().fit();
		System.out.printf("undistort: raw tiles residual rms %.3f px -> fit %.3f px; undistorted tiles %.3f px " +
			"(K %.3g -> %.3g)%n", first.before.rms, first.after.rms, again.before.rms, first.modelValues[0],
			again.modelValues[0]);
		assertTrue(again.before.rms < 1.15 * first.after.rms + 0.02, again.before.rms + " vs " + first.after.rms);
		assertTrue(first.before.rms > 3 * again.before.rms, "the raw tiles disagree far more");
		assertEquals(0, again.modelValues[0], 0.05 * first.modelValues[0], "no distortion left");
	}

	@Test
	void renderSpecsAreWrittenWithTheNewImagesAndWithoutTheLensCorrection() throws Exception {
		final Path out = dir.resolve("undistorted-specs");
		final UndistortPipeline.Summary u = UndistortPipeline.run(options(specs, viaSpecs.resultFile(), out,
			StripResampler.Interpolation.BICUBIC, 1), Progress.NONE);
		final TileSpecCollection c = RenderSpecsFile.read(u.project);
		assertEquals(TileSpecCollection.Shape.RESOLVED, c.shape);
		for (final TileSpec t : c.tiles()) {
			assertTrue(t.imageUrl.startsWith("file:") && t.imageUrl.endsWith(".tif"), t.imageUrl);
			assertTrue(Files.isRegularFile(java.nio.file.Paths.get(java.net.URI.create(t.imageUrl))));
			// the canvas origin first, then the tile's own transforms (no lens correction was there, none is removed)
			assertEquals(3, t.transforms.children().size(), t.transforms.toString());
			assertEquals("mpicbg.trakem2.transform.TranslationModel2D", t.transforms.children().get(0).className());
		}
		// a tile spec that carries the lens correction first gets it removed
		@SuppressWarnings("unchecked")
		final Map<String, Object> json = (Map<String, Object>) Json.parse(new String(Files.readAllBytes(specs),
			StandardCharsets.UTF_8));
		@SuppressWarnings("unchecked")
		final Map<String, Object> shared = (Map<String, Object>) json.get("transformIdToSpecMap");
		@SuppressWarnings("unchecked")
		final Map<String, Object> lens = (Map<String, Object>) Json.parse(new String(Files.readAllBytes(dir.resolve(
			"specs").resolve("render_transform.json")), StandardCharsets.UTF_8));
		shared.put((String) lens.get("id"), lens);
		for (final Object t : ((Map<String, Object>) json.get("tileIdToSpecMap")).values()) {
			@SuppressWarnings("unchecked")
			final List<Object> list = (List<Object>) ((Map<String, Object>) ((Map<String, Object>) t).get("transforms"))
				.get("specList");
			list.add(0, RenderMontage.map("type", "ref", "refId", lens.get("id")));
		}
		final Path lensSpecs = dir.resolve("lens-specs").resolve("tiles.json");
		AtomicFiles.write(lensSpecs, RenderSpecsFile.encode(json));
		final Path out2 = dir.resolve("undistorted-lens-specs");
		final UndistortPipeline.Summary u2 = UndistortPipeline.run(options(lensSpecs, viaSpecs.resultFile(), out2,
			StripResampler.Interpolation.BICUBIC, 3), Progress.NONE);
		for (final TileSpec t : RenderSpecsFile.read(u2.project).tiles()) assertEquals(3, t.transforms.children().size());
		// the same pixels, with 3 threads as with 1
		for (final Path img : u.images.values())
			assertArrayEquals(Files.readAllBytes(img), Files.readAllBytes(out2.resolve(img.getFileName())));
	}

	/**
	 * A uniform raw tile (value 200), undistorted through a strong division model (about 13 px at the corners),
	 * shrinking (K > 0) and stretching (K < 0): every raw pixel lands in the corrected tile (the covered area is the
	 * area of the raw tile's outline mapped through the written correction, and content touches the canvas's edges
	 * at a few points only), and the black bands along the borders are only as wide as the correction's non-affine
	 * part. The pixel size is the written correction's, whose least-squares affine over the tile is removed
	 * (AffineFreeCorrectionTest).
	 */
	@Test
	void keepsThePixelSizeAndEveryRawPixel() throws Exception {
		for (final double k : new double[] { 2e-7, -2e-7 }) {
			final Path f = dir.resolve("borders" + (k > 0 ? "+" : "-"));
			Files.createDirectories(f);
			final int w = 640, h = 480;
			final ij.process.ByteProcessor bp = new ij.process.ByteProcessor(w, h);
			bp.setValue(200);
			bp.fill();
			new ij.io.FileSaver(new ij.ImagePlus("a", bp)).saveAsTiff(f.resolve("a.tif").toString());
			final Path project = f.resolve("p.xml"), model = f.resolve("result.json");
			AtomicFiles.write(project, org.overlaplens.trakem2.TrakEM2ProjectCreator.encode("p", java.util.Arrays.asList(new org.overlaplens
				.trakem2.TrakEM2ProjectCreator.NewPatch("a", "a.tif", w, h, 0, 0, 255, 100, 50))));
			Files.write(model, ("{\"model\": {\"type\": \"division\", \"K\": " + k + ", \"center\": [330, 235], " +
				"\"tile_size\": [640, 480]}}").getBytes(StandardCharsets.UTF_8));
			final UndistortPipeline.Summary u = UndistortPipeline.run(options(project, model, f.resolve("out"),
				StripResampler.Interpolation.BILINEAR, 1), Progress.NONE);
			final ij.process.ImageProcessor out = ij.IJ.openImage(u.images.values().iterator().next().toString())
				.getProcessor();
			final int ow = out.getWidth(), oh = out.getHeight();
			long covered = 0;
			for (int y = 0; y < oh; y++) for (int x = 0; x < ow; x++) if (out.get(x, y) > 100) covered++;
			// the black bands, away from the corners (an eighth of the side)
			int band = 0;
			for (int y = oh / 8; y < oh - oh / 8; y++) {
				int a = 0, b = 0;
				while (a < ow && out.get(a, y) <= 100) a++;
				while (b < ow && out.get(ow - 1 - b, y) <= 100) b++;
				band = Math.max(band, Math.max(a, b));
			}
			for (int x = ow / 8; x < ow - ow / 8; x++) {
				int a = 0, b = 0;
				while (a < oh && out.get(x, a) <= 100) a++;
				while (b < oh && out.get(x, oh - 1 - b) <= 100) b++;
				band = Math.max(band, Math.max(a, b));
			}
			int onEdge = 0;
			for (int x = 0; x < ow; x++) onEdge += (out.get(x, 0) > 100 ? 1 : 0) + (out.get(x, oh - 1) > 100 ? 1 : 0);
			for (int y = 0; y < oh; y++) onEdge += (out.get(0, y) > 100 ? 1 : 0) + (out.get(ow - 1, y) > 100 ? 1 : 0);
			// the area inside the raw tile's outline (pixel edges) mapped through the written correction (shoelace)
			final org.overlaplens.model.AffineFreeCorrection c = org.overlaplens.model.AffineFreeCorrection.of(
				org.overlaplens.model.RadialDivisionModel.division(w, h, k, 330, 235), w, h);
			double area = 0;
			final double[] a = new double[2], b = new double[2];
			final int n = 2 * (w + h);
			for (int i = 0; i < n; i++) {
				outline(i, w, h, c, a);
				outline((i + 1) % n, w, h, c, b);
				area += a[0] * b[1] - a[1] * b[0];
			}
			area = Math.abs(area) / 2;
			System.out.printf("undistort borders, K %.1e: %d x %d px -> %d x %d px, covered %.4f of the mapped outline's " +
				"area (%.4f of the raw tile's), black bands up to %d px, %d canvas-edge pixels with content%n", k, w, h, ow,
				oh, covered / area, covered / (double) (w * h), band, onEdge);
			assertEquals(1, covered / area, 0.003, "every raw pixel is in the corrected tile");
			assertTrue(onEdge < 0.25 * 2 * (ow + oh), "content reaches the canvas edge along a short stretch only: " + onEdge);
			// a black band is as wide as the spread of the written correction's displacement along its edge
			double moved = 0;
			for (int i = 0; i < n; i++) {
				outline(i, w, h, (x, y, o) -> {
					o[0] = x;
					o[1] = y;
				}, b);
				outline(i, w, h, c, a);
				moved = Math.max(moved, Math.hypot(a[0] - b[0], a[1] - b[1]));
			}
			assertTrue(band <= 2 * moved + 1, "black bands up to " + band + " px, the correction moves the outline by up " +
				"to " + moved + " px");
			// the relinked project holds the larger canvas
			final TrakEM2Patch p = TrakEM2ProjectReader.read(u.project).patches().get(0);
			assertEquals(ow, p.oWidth);
			assertEquals(oh, p.oHeight);
		}
	}

	/** Point i of the raw tile's outline (pixel edges, -0.5 .. size - 0.5, one per px, counter-clockwise), mapped. */
	private static void outline(final int i, final int w, final int h, final org.overlaplens.model.PointMap c,
		final double[] out)
	{
		final double x, y;
		if (i < w) { x = i - 0.5; y = -0.5; }
		else if (i < w + h) { x = w - 0.5; y = i - w - 0.5; }
		else if (i < 2 * w + h) { x = w - 0.5 - (i - w - h); y = h - 0.5; }
		else { x = -0.5; y = h - 0.5 - (i - 2 * w - h); }
		c.apply(x, y, out);
	}

	@Test
	void inputsAreNeverOverwritten() {
		final Path folder = montage.project.getParent();
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> UndistortPipeline.run(options(montage.project, viaXml.resultFile(), folder,
			StripResampler.Interpolation.BILINEAR, 1), Progress.NONE));
		assertTrue(e.getMessage().contains("choose another --out"), e.getMessage());
		// the specs' folder does not hold the images, but the specs themselves would be replaced
		final OverlapLensException s = assertThrows(OverlapLensException.class, () -> UndistortPipeline.run(options(specs, viaXml.resultFile(), specs.getParent(),
			StripResampler.Interpolation.BILINEAR, 1), Progress.NONE));
		assertTrue(s.getMessage().contains("holds the input tiles.json"), s.getMessage());
	}

	@Test
	void aTileOfAnotherSizeIsAWarningThroughProgress() throws Exception {
		final Path f = dir.resolve("sizes");
		Files.createDirectories(f);
		final ij.process.ByteProcessor bp = new ij.process.ByteProcessor(64, 64);
		for (int i = 0; i < 64 * 64; i++) bp.set(i, i % 251);
		new ij.io.FileSaver(new ij.ImagePlus("a", bp)).saveAsTiff(f.resolve("a.tif").toString());
		final Path specs = f.resolve("s.json"), model = f.resolve("result.json");
		Files.write(specs, ("[{\"tileId\": \"a\", \"width\": 64, \"height\": 64, \"mipmapLevels\": {\"0\": " +
			"{\"imageUrl\": \"a.tif\"}}}, {\"tileId\": \"b\", \"width\": 32, \"height\": 32, \"mipmapLevels\": " +
			"{\"0\": {\"imageUrl\": \"b.tif\"}}}]").getBytes(StandardCharsets.UTF_8));
		Files.write(model, ("{\"model\": {\"type\": \"division\", \"K\": 1e-6, \"center\": [32, 32], " +
			"\"tile_size\": [64, 64]}}").getBytes(StandardCharsets.UTF_8));
		final List<String> lines = new java.util.ArrayList<>();
		final UndistortPipeline.Summary u = UndistortPipeline.run(options(specs, model, f.resolve("out"),
			StripResampler.Interpolation.BILINEAR, 1), (stage, message) -> lines.add(stage + ": " + message));
		assertEquals(1, u.skipped.size(), u.skipped.toString());
		assertEquals(3, lines.size(), lines.toString());
		assertTrue(lines.get(0).matches("warning: .* is 32 x 32 px, not the model's 64 x 64; left as it is"), lines
			.get(0));
		assertTrue(lines.get(1).startsWith("undistort: ") && lines.get(1).endsWith("a.tif"), lines.get(1));
		assertTrue(lines.get(2).startsWith("undistort: undistorted 1 of 2 tiles (bilinear) -> "), lines.get(2));
	}

	@Test
	void warnsWhenTheVerdictIsNotApplyInApplysWords() throws Exception {
		// the hunt: undistort resampled every tile of an "insufficient_data" result without a word; apply warns
		final Path f = dir.resolve("verdict");
		Files.createDirectories(f);
		final ij.process.ByteProcessor bp = new ij.process.ByteProcessor(64, 64);
		for (int i = 0; i < 64 * 64; i++) bp.set(i, i % 251);
		new ij.io.FileSaver(new ij.ImagePlus("a", bp)).saveAsTiff(f.resolve("a.tif").toString());
		final Path specs = f.resolve("s.json");
		Files.write(specs, ("[{\"tileId\": \"a\", \"width\": 64, \"height\": 64, \"mipmapLevels\": {\"0\": " +
			"{\"imageUrl\": \"a.tif\"}}}]").getBytes(StandardCharsets.UTF_8));
		for (final String decision : new String[] { "insufficient_data", "no_distortion", "apply" }) {
			final Path model = f.resolve(decision + ".json");
			Files.write(model, ("{\"model\": {\"type\": \"division\", \"K\": 1e-6, \"center\": [32, 32], " +
				"\"tile_size\": [64, 64]}, \"verdict\": {\"decision\": \"" + decision + "\", \"reasons\": [], " +
				"\"next_step\": \"acquire a 3x3 montage\"}}").getBytes(StandardCharsets.UTF_8));
			final List<String> warnings = new java.util.ArrayList<>();
			UndistortPipeline.run(options(specs, model, f.resolve("out-" + decision),
				StripResampler.Interpolation.BILINEAR, 1),
				(stage, message) -> {
					if (stage.equals("warning")) warnings.add(message);
				});
			final List<String> applys = new java.util.ArrayList<>();
			ApplyPipeline.warnUnlessApply((java.util.Map<String, Object>) org.overlaplens.util.Json.read(model), model,
				(stage, message) -> applys.add(message));
			assertEquals(applys, warnings, decision);
			assertEquals(decision.equals("apply") ? 0 : 1, warnings.size(), warnings.toString());
		}
	}
}
