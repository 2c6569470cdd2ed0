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
		final UndistortPipeline.Summary u = UndistortPipeline.run(montage.project, viaXml.resultFile(), dir.resolve(
			"undistorted"), StripResampler.Interpolation.BILINEAR, Progress.lines(new PrintWriter(log, true)));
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
		final UndistortPipeline.Summary u = UndistortPipeline.run(specs, viaSpecs.resultFile(), out,
			StripResampler.Interpolation.BICUBIC, Progress.NONE);
		final TileSpecCollection c = RenderSpecsFile.read(u.project);
		assertEquals(TileSpecCollection.Shape.RESOLVED, c.shape);
		for (final TileSpec t : c.tiles()) {
			assertTrue(t.imageUrl.startsWith("file:") && t.imageUrl.endsWith(".tif"), t.imageUrl);
			assertTrue(Files.isRegularFile(java.nio.file.Paths.get(java.net.URI.create(t.imageUrl))));
			assertEquals(2, t.transforms.children().size(), "no lens correction was there, none is removed");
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
		RenderSpecsFile.write(lensSpecs, json);
		final Path out2 = dir.resolve("undistorted-lens-specs");
		final UndistortPipeline.Summary u2 = UndistortPipeline.run(lensSpecs, viaSpecs.resultFile(), out2,
			StripResampler.Interpolation.BICUBIC, 3, Progress.NONE);
		for (final TileSpec t : RenderSpecsFile.read(u2.project).tiles()) assertEquals(2, t.transforms.children().size());
		// the same pixels, with 3 threads as with 1
		for (final Path img : u.images.values())
			assertArrayEquals(Files.readAllBytes(img), Files.readAllBytes(out2.resolve(img.getFileName())));
	}

	@Test
	void inputsAreNeverOverwritten() {
		final Path folder = montage.project.getParent();
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> UndistortPipeline.run(
			montage.project, viaXml.resultFile(), folder, StripResampler.Interpolation.BILINEAR, Progress.NONE));
		assertTrue(e.getMessage().contains("choose another --out"), e.getMessage());
		// the specs' folder does not hold the images, but the specs themselves would be replaced
		final OverlapLensException s = assertThrows(OverlapLensException.class, () -> UndistortPipeline.run(specs,
			viaXml.resultFile(), specs.getParent(), StripResampler.Interpolation.BILINEAR, Progress.NONE));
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
		final UndistortPipeline.Summary u = UndistortPipeline.run(specs, model, f.resolve("out"), StripResampler
			.Interpolation.BILINEAR, (stage, message) -> lines.add(stage + ": " + message));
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
			UndistortPipeline.run(specs, model, f.resolve("out-" + decision), StripResampler.Interpolation.BILINEAR,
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
