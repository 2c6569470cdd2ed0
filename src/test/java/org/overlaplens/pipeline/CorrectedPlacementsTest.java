package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.model.TilePlacement;
import org.overlaplens.trakem2.CoordinateTransformSpec;
import org.overlaplens.trakem2.NonLinearTransform;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2Project;
import org.overlaplens.trakem2.TrakEM2ProjectReader;
import org.overlaplens.trakem2.TransformBoundingBox;
import org.overlaplens.util.Json;

/**
 * corrected.xml fits as written (issue 25): parsed back on its own, each inlier match of matches.csv mapped
 * through its patch's NonLinearTransform and then the patch's affine (TrakEM2's order: coordinate transform,
 * then the bounding-box origin and the transform attribute), the two points of a match land within ~1.1x the
 * fit's after-residual of each other; the raw project is further apart.
 */
public class CorrectedPlacementsTest {

	@TempDir
	static Path dir;

	static SynthPipeline.Result montage;

	@BeforeAll
	static void render() {
		final SynthPipeline.Options s = new SynthPipeline.Options();
		s.out = dir.resolve("montage");
		s.tile = 1024;
		s.offsetError = 4;
		s.seed = 5;
		s.threads = 2;
		montage = SynthPipeline.run(s);
	}

	@Test
	void translationTilesFitAsWritten() throws Exception {
		fitsAsWritten(TilePlacement.TRANSLATION, "translation");
	}

	@Test
	void rigidTilesFitAsWritten() throws Exception {
		fitsAsWritten(TilePlacement.RIGID, "rigid");
	}

	@Test
	void similarityTilesFitAsWritten() throws Exception {
		fitsAsWritten(TilePlacement.SIMILARITY, "similarity");
	}

	private static void fitsAsWritten(final TilePlacement tiles, final String name) throws Exception {
		final EstimateOptions o = new EstimateOptions();
		o.project = montage.project;
		o.outDir = dir.resolve(name);
		o.fit.tileModel = tiles;
		o.fit.tileModelAuto = false;
		o.threads = 2;
		new EstimatePipeline(o, Progress.NONE).run();
		@SuppressWarnings("unchecked")
		final Map<String, Object> result = (Map<String, Object>) Json.parse(new String(Files.readAllBytes(o.outDir
			.resolve("result.json")), StandardCharsets.UTF_8));
		final double after = ((Number) ((Map<?, ?>) ((Map<?, ?>) result.get("residual_px")).get("after")).get("rms"))
			.doubleValue();
		final List<String[]> inliers = inliers(o.outDir.resolve("matches.csv"));
		final TrakEM2Project corrected = TrakEM2ProjectReader.read(o.outDir.resolve("corrected.xml"));
		final double asWritten = disagreement(corrected, inliers, true);
		final double raw = disagreement(TrakEM2ProjectReader.read(montage.project), inliers, false);
		System.out.println(name + ": as written " + asWritten + ", after " + after + ", raw " + raw);
		assertTrue(asWritten <= 1.1 * after, name + ": corrected.xml as written " + asWritten + " px against the fit's " +
			after + " px");
		assertTrue(asWritten < 0.6 * raw, name + ": corrected.xml " + asWritten + " px, the raw project " + raw + " px");
		// result.json says the same
		final Map<?, ?> cp = (Map<?, ?>) result.get("corrected_project");
		assertEquals("fitted", cp.get("placements"));
		assertEquals(asWritten, ((Number) cp.get("inlier_rms_px")).doubleValue(), 1e-6 * (1 + asWritten));
		assertEquals(raw, ((Number) cp.get("raw_inlier_rms_px")).doubleValue(), 1e-6 * (1 + raw));
		// the written correction keeps the pixel size: what was removed is recorded, and is near the identity
		final Map<?, ?> removed = (Map<?, ?>) result.get("correction_affine_removed");
		assertEquals(6, ((List<?>) removed.get("matrix")).size());
		assertTrue(Math.abs(((Number) removed.get("area_scale")).doubleValue() - 1) < 0.1);
	}

	@Test
	void applyMovesTheTilesAsEstimateDoesUnlessAskedToKeepThem() throws Exception {
		final EstimateOptions o = new EstimateOptions();
		o.project = montage.project;
		o.outDir = dir.resolve("for-apply");
		o.fit.tileModel = TilePlacement.RIGID;
		o.fit.tileModelAuto = false;
		o.threads = 2;
		new EstimatePipeline(o, Progress.NONE).run();
		final List<String[]> inliers = inliers(o.outDir.resolve("matches.csv"));
		final double estimated = disagreement(TrakEM2ProjectReader.read(o.outDir.resolve("corrected.xml")), inliers,
			true);
		final Path moved = dir.resolve("applied.xml"), kept = dir.resolve("kept.xml");
		final ApplyPipeline.Summary s = ApplyPipeline.run(ApplyPipelineTest.options(montage.project, o.outDir
			.resolve("result.json"), moved), Progress.NONE);
		assertEquals(s.corrected, s.placed);
		assertEquals(estimated, disagreement(TrakEM2ProjectReader.read(moved), inliers, true), 1e-9,
			"apply writes what estimate wrote");
		final ApplyPipeline.Options keep = ApplyPipelineTest.options(montage.project, o.outDir.resolve(
			"result.json"), kept);
		keep.keepPositions = true;
		final ApplyPipelineTest.Recorded lines = new ApplyPipelineTest.Recorded();
		assertTrue(ApplyPipeline.run(keep, lines).placed.isEmpty());
		assertTrue(lines.lines.toString().contains("positions kept (--keep-positions)"), lines.lines.toString());
		// kept: each patch's transform is its old one plus the correction's bounding-box origin
		final TrakEM2Project in = TrakEM2ProjectReader.read(montage.project), k = TrakEM2ProjectReader.read(kept);
		for (final TrakEM2Patch p : in.patches()) {
			final TrakEM2Patch c = k.patch(p.oid);
			final TransformBoundingBox box = TransformBoundingBox.of(NonLinearTransform.parse(c.transforms.get(0).data),
				c.oWidth, c.oHeight, c.mres);
			final double[] a = p.affine(), b = c.affine();
			assertEquals(a[4] + box.x, b[4], 1e-9);
			assertEquals(a[5] + box.y, b[5], 1e-9);
		}
		assertTrue(disagreement(k, inliers, true) > 2 * estimated, "kept positions do not fit as well");
	}

	@Test
	void renderSpecsGetTheSameCorrectedTiles() throws Exception {
		final Path specs = RenderMontage.write(montage.project, dir.resolve("specs").resolve("tiles.json"));
		final EstimateOptions o = new EstimateOptions();
		o.project = specs;
		o.outDir = dir.resolve("render");
		o.fit.tileModel = TilePlacement.RIGID;
		o.fit.tileModelAuto = false;
		o.threads = 2;
		new EstimatePipeline(o, Progress.NONE).run();
		@SuppressWarnings("unchecked")
		final Map<String, Object> result = (Map<String, Object>) Json.parse(new String(Files.readAllBytes(o.outDir
			.resolve("result.json")), StandardCharsets.UTF_8));
		final double after = ((Number) ((Map<?, ?>) ((Map<?, ?>) result.get("residual_px")).get("after")).get("rms"))
			.doubleValue();
		final org.overlaplens.render.TileSpecCollection c = org.overlaplens.io.RenderSpecsFile.read(o.outDir.resolve(
			"corrected_tiles.json"));
		final Map<String, org.overlaplens.render.TilePlacementSpec> byTile = new java.util.HashMap<>();
		for (final org.overlaplens.render.TileSpec t : c.tiles()) byTile.put(t.tileId, org.overlaplens.render
			.TilePlacementSpec.of(t, c.shared(), "corrected_tiles.json"));
		// patch titles are the tile ids; matches.csv names the patches by oid
		final TrakEM2Project asRead = MontageInput.read(specs).project;
		double s = 0;
		final List<String[]> inliers = inliers(o.outDir.resolve("matches.csv"));
		final double[] a = new double[2], b = new double[2];
		for (final String[] m : inliers) {
			place(byTile.get(asRead.patch(m[0]).title), Double.parseDouble(m[1]), Double.parseDouble(m[2]), a);
			place(byTile.get(asRead.patch(m[3]).title), Double.parseDouble(m[4]), Double.parseDouble(m[5]), b);
			s += (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]);
		}
		final double rms = Math.sqrt(s / inliers.size());
		System.out.println("render: corrected_tiles.json as written " + rms + ", after " + after);
		assertTrue(rms <= 1.1 * after, "corrected_tiles.json as written " + rms + " px against the fit's " + after);
	}

	/** A tile spec's leaves: the lens correction (its only non-affine leaf), then the affine. */
	private static void place(final org.overlaplens.render.TilePlacementSpec t, final double x, final double y,
		final double[] out)
	{
		assertEquals(1, t.nonAffine.size());
		NonLinearTransform.parse(t.nonAffine.get(0).dataString()).apply(x, y, out);
		final double[] m = t.affine;
		final double u = out[0], v = out[1];
		out[0] = m[0] * u + m[2] * v + m[4];
		out[1] = m[1] * u + m[3] * v + m[5];
	}

	/** Inlier matches of matches.csv: {tile_a, x_a, y_a, tile_b, x_b, y_b}. */
	public static List<String[]> inliers(final Path csv) throws Exception {
		final List<String> lines = Files.readAllLines(csv, StandardCharsets.UTF_8);
		final String[] head = lines.get(0).split(",");
		assertEquals("inlier", head[head.length - 1]);
		final List<String[]> out = new java.util.ArrayList<>();
		for (final String l : lines.subList(1, lines.size())) {
			final String[] f = l.split(",");
			if (!Boolean.parseBoolean(f[f.length - 1])) continue;
			out.add(f);
		}
		assertTrue(out.size() > 100, "inliers: " + out.size());
		return out;
	}

	/**
	 * The rms distance between the two points of each match in the layer of project p: raw pixel -> the patch's
	 * NonLinearTransform (when lens) -> minus its bounding box's origin -> the patch's transform attribute.
	 */
	public static double disagreement(final TrakEM2Project p, final List<String[]> matches, final boolean lens) {
		double s = 0;
		final double[] a = new double[2], b = new double[2];
		for (final String[] m : matches) {
			world(p, m[0], Double.parseDouble(m[1]), Double.parseDouble(m[2]), lens, a);
			world(p, m[3], Double.parseDouble(m[4]), Double.parseDouble(m[5]), lens, b);
			s += (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]);
		}
		return Math.sqrt(s / matches.size());
	}

	private static void world(final TrakEM2Project p, final String oid, final double x, final double y,
		final boolean lens, final double[] out)
	{
		final TrakEM2Patch patch = p.patch(oid);
		final double[] at = patch.affine();
		double u = x, v = y;
		if (lens) {
			assertEquals(1, patch.transforms.size());
			final CoordinateTransformSpec ct = patch.transforms.get(0);
			assertEquals(NonLinearTransform.CLASS_NAME, ct.className);
			final NonLinearTransform t = NonLinearTransform.parse(ct.data);
			final TransformBoundingBox box = TransformBoundingBox.of(t, patch.oWidth, patch.oHeight, patch.mres);
			t.apply(x, y, out);
			u = out[0] - box.x;
			v = out[1] - box.y;
		}
		else assertTrue(patch.transforms.isEmpty());
		out[0] = at[0] * u + at[2] * v + at[4];
		out[1] = at[1] * u + at[3] * v + at[5];
	}
}
