package org.overlaplens.pipeline;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.overlaplens.io.ResultJson;
import org.overlaplens.io.RenderTransformJson;
import org.overlaplens.io.NonLinearTransformJson;
import org.overlaplens.io.AnalysisCsv;
import org.overlaplens.io.MatchesCsv;
import org.overlaplens.io.RenderSpecsFile;
import org.overlaplens.model.AffineFreeCorrection;
import org.overlaplens.report.EstimateFigures;
import org.overlaplens.report.EstimateReport;
import org.overlaplens.report.EstimateRun;
import org.overlaplens.report.ReportTables;
import org.overlaplens.report.VerdictText;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2Project;
import org.overlaplens.util.Json;

/**
 * Writes an estimate's outputs from what it found on the layer: tables and figures first, the corrected
 * project (with its mipmaps folder) and render_transform.json, result.json last, so a run that fails on the
 * way leaves no result.json; then run.json with the timings.
 */
final class EstimateOutputs {

	/** Files of DIR that a run replaces or deletes (a failed one too). */
	static final String[] NAMES = { "corrected.xml", "result.json", "error.txt",
		"run.json", "matches.csv", "report.html", "patch_stats.csv", "band_regression.csv", "sweep.csv",
		"figure1_patch_stats.png", "residuals_before.png", "residuals_after.png", "residual_vs_radius.png",
		"correction_field.png", "sweep.png", "render_transform.json", "correction_magnitude.png",
		"correction_uncertainty.png", "corrected_tiles.json" };

	private EstimateOutputs() {}

	static EstimateResult write(final OutputFolder folder, final EstimateOptions o, final MontageInput input,
		final TileSelection sel, final LayerEstimate layer, final InputChecksums checksums, final StageTimer timer,
		final Progress progress)
	{
		timer.start("write");
		final TrakEM2Project project = input.project;
		final Path out = folder.dir();
		// the raw tiles were measured, so an earlier lens correction in the project is superseded, not stacked
		final ApplyPipeline.Options ao = new ApplyPipeline.Options();
		ao.replace = true;
		ao.createMipmaps = false;
		// the correction without its affine part, the fitted placements carrying it: the project fits as written
		final int[] tile = layer.placed.tileSize();
		final AffineFreeCorrection written = AffineFreeCorrection.of(layer.fit.model, tile[0], tile[1]);
		final Map<String, double[]> placements = CorrectedPlacements.of(layer.fit, written, layer.placed.geometry()
			.get(0));
		final ApplyPipeline.Summary applied = ApplyPipeline.correct(project, written, layer.fit.model.type(), tile,
			out.resolve("corrected.xml"), false, o.fit.degree, ao, new LinkedHashMap<>(), placements, null, c -> folder
				.writeBytes("corrected.xml", c.bytes), progress.warningsOnly());
		final Map<String, Object> result = ResultJson.build(layer.fit, NonLinearTransformJson.of(applied.fit));
		result.put("correction_affine_removed", CorrectedPlacements.removedJson(written));
		final boolean allPlaced = applied.placed.size() == placements.size();
		result.put("corrected_placements", CorrectedPlacements.toJson(placements, allPlaced));
		result.put("corrected_project", asWritten(project, layer, applied, placements, allPlaced));
		addWarnings(result, layer.placementWarnings);
		addWarnings(result, layer.layerWarnings);
		result.put("input", inputSummary(project, sel, layer, checksums));
		result.put("analysis", analysisSummary(sel, layer));
		result.put("options", o.toMap());

		folder.write("matches.csv", MatchesCsv.encode(layer.matches, layer.fit.matchResiduals()));
		final EstimateRun run = LayerReport.of(o, project, layer, result, applied);
		final EstimateFigures figures = EstimateFigures.make(run, layer.matches, layer.placed.offsets());
		for (final String file : figures.images.keySet()) folder.writeBytes(file, figures.png(file));
		if (layer.analysis.patches != null) {
			folder.write("patch_stats.csv", AnalysisCsv.patchStatistics(layer.analysis.patches));
			folder.write("band_regression.csv", AnalysisCsv.bandRegression(layer.analysis.bands));
		}
		if (layer.sweep != null) folder.write("sweep.csv", AnalysisCsv.sweep(layer.sweep.rows));
		final Map<String, List<List<String>>> tables = ReportTables.tables(layer.fit, run.analyses, run.sweep);
		folder.writeString("report.html", EstimateReport.html(run, figures, tables));
		// the corrected project's mipmaps folder appears with it (TrakEM2 resolves it beside the XML)
		if (applied.mipmapsFolder != null) folder.createdFolder(applied.mipmapsFolder);
		folder.write("render_transform.json", RenderTransformJson.encode(applied.fit));
		// read from render specs: the corrected project in their form too
		if (input.render != null) folder.write("corrected_tiles.json", RenderSpecsFile.encode(CorrectedTileSpecs.of(input,
			o.project, applied.fit.transform.format(), placements, applied.placed)));
		folder.delete("error.txt");
		folder.writeString("result.json", Json.write(result));
		timer.stop();
		timer.background("checksums", checksums.seconds());
		folder.writeString("run.json", Json.write(timer.toJson(o.threads)));
		final Object decision = result.get("verdict") instanceof Map ? ((Map<?, ?>) result.get("verdict")).get(
			"decision") : null;
		final String fits = VerdictText.fitsAsWritten(result);
		progress.stage("done", "wrote " + out.resolve("result.json") + ", corrected.xml (" + applied.corrected.size() +
			" patches) and report.html" + ("apply".equals(decision) && fits != null ? "; " + fits + "; re-running the " +
				"montage is optional" : ""));
		return new EstimateResult(out, layer.fit, result, figures.images, tables);
	}

	/**
	 * result.json's "corrected_project": how far apart the inlier matches land in the raw project and in
	 * corrected.xml as written (its NonLinearTransform, then each patch's placement), rms px; the second only when
	 * every fitted tile was moved to its fitted placement.
	 */
	private static Map<String, Object> asWritten(final TrakEM2Project project, final LayerEstimate layer,
		final ApplyPipeline.Summary applied, final Map<String, double[]> placements, final boolean allPlaced)
	{
		final Map<String, double[]> raw = new LinkedHashMap<>();
		for (final TrakEM2Patch p : layer.patches) raw.put(p.oid, p.affine());
		final Map<String, Object> m = new LinkedHashMap<>();
		m.put("placements", allPlaced ? "fitted" : "kept");
		m.put("raw_inlier_rms_px", CorrectedPlacements.disagreement(layer.matches, layer.fit.matchResiduals(), (x, y,
			out) -> {
			out[0] = x;
			out[1] = y;
		}, raw));
		m.put("inlier_rms_px", allPlaced ? CorrectedPlacements.disagreement(layer.matches, layer.fit.matchResiduals(),
			applied.fit.transform, placements) : null);
		m.put("definition", "rms over the fit's inlier matches of the distance between a match's two points in the " +
			"layer, each raw point through the patch's NonLinearTransform and then its placement (raw: the input " +
			"project's patch affines alone)");
		return m;
	}

	@SuppressWarnings("unchecked")
	private static void addWarnings(final Map<String, Object> result, final List<String> extra) {
		if (extra.isEmpty()) return;
		final Object w = result.get("warnings");
		final List<Object> all = w instanceof List ? new ArrayList<>((List<Object>) w) : new ArrayList<>();
		all.addAll(extra);
		result.put("warnings", all);
	}

	/**
	 * result.json's "analysis": which four tiles Figure 1 and Table 2 (patch_stats.csv, band_regression.csv)
	 * were computed on, by oid and project index, and the region's size; or only the note saying why none.
	 */
	private static Map<String, Object> analysisSummary(final TileSelection sel, final LayerEstimate layer) {
		final FourWayOverlapAnalysis a = layer.analysis;
		final Map<String, Object> m = new LinkedHashMap<>();
		if (a.block != null) {
			final List<Object> oids = new ArrayList<>(), indices = new ArrayList<>();
			for (final int i : a.block) {
				oids.add(layer.patches.get(i).oid);
				indices.add(sel.indices[i]);
			}
			m.put("tiles", oids);
			m.put("indices", indices);
			m.put("region_px", new double[] { a.region.rect(0).width(), a.region.rect(0).height() });
		}
		m.put("note", a.note);
		return m;
	}

	/** result.json's "input": the project and images with their SHA-256, per tile and per pair what was found. */
	private static Map<String, Object> inputSummary(final TrakEM2Project project, final TileSelection sel,
		final LayerEstimate layer, final InputChecksums checksums)
	{
		final Map<String, Object> in = new LinkedHashMap<>();
		in.put("project", project.file.getFileName().toString());
		in.put("project_sha256", checksums.get(project.file));
		in.put("layer_z", sel.layer.z);
		final List<Object> ts = new ArrayList<>();
		for (int i = 0; i < layer.patches.size(); i++) {
			final TrakEM2Patch p = layer.patches.get(i);
			final Map<String, Object> t = new LinkedHashMap<>();
			t.put("index", sel.indices[i]);
			t.put("oid", p.oid);
			t.put("title", p.title);
			t.put("image", p.imagePath.getFileName().toString());
			t.put("image_sha256", checksums.get(p.imagePath));
			t.put("features", layer.featureCounts[i]);
			t.put("offset_correction", new double[] { layer.shift[i][0], layer.shift[i][1] });
			ts.add(t);
		}
		in.put("tiles", ts);
		final List<Object> ps = new ArrayList<>();
		for (int k = 0; k < layer.overlaps.size(); k++) {
			final Map<String, Object> p = new LinkedHashMap<>();
			p.put("pair", layer.overlaps.get(k).label());
			p.put("kind", layer.overlaps.get(k).kind());
			p.put("translation_estimate", new double[] { layer.estimates.get(k).dx, layer.estimates.get(k).dy });
			p.put("translation_support", layer.estimates.get(k).support);
			p.put("matches", layer.pairs.get(k).size());
			ps.add(p);
		}
		in.put("pairs", ps);
		return in;
	}
}
