package org.overlaplens.pipeline;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.overlaplens.analysis.BandRegression;
import org.overlaplens.fit.CorrectionUncertainty;
import org.overlaplens.fit.LensFit;
import org.overlaplens.fit.ModelChoiceRecord;
import org.overlaplens.fit.OffsetSweep;
import org.overlaplens.fit.ResidualStats;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.FieldError;
import org.overlaplens.model.LensModel;
import org.overlaplens.report.HtmlReport;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2Project;
import org.overlaplens.util.NumberText;
import org.overlaplens.util.Software;

/**
 * report.html of an estimate run and the tables it shares with Fiji's results tables: the verdict first, then
 * the model with its uncertainty and units, where the correction moves the tile, the tiles (title, oid, index,
 * file, position) with their residuals before and after, the method's Figure 1 and Table 2 with a reading, the
 * figures, the sweep, inputs with checksums, every option, and the command that reproduces the run.
 */
final class EstimateReport {

	private EstimateReport() {}

	/** Table title -> rows (first row = header), in report order. */
	static Map<String, List<List<String>>> tables(final LensFit fit, final FourWayOverlapAnalysis analyses,
		final LayerEstimate.Sweep sweep)
	{
		final Map<String, List<List<String>>> t = new LinkedHashMap<>();
		final List<List<String>> model = new ArrayList<>();
		model.add(Arrays.asList("parameter", "value", "standard error"));
		final String[] names = fit.model.reportNames();
		for (int i = 0; i < names.length; i++)
			model.add(Arrays.asList(names[i] + unit(names[i]).replaceFirst("^ (.+)$", " ($1)"), g(fit.modelValues[i]),
				fit.modelStandardErrors == null ? "" : g(fit.modelStandardErrors[i])));
		t.put("Model (" + fit.model.type() + ")", model);

		final List<List<String>> res = new ArrayList<>();
		res.add(Arrays.asList("residual (px)", "n", "rms", "median", "p95", "max"));
		res.add(stats("before (offsets only)", fit.before));
		res.add(stats("after (inliers)", fit.after));
		if (fit.heldout != null) res.add(stats("held out (k-fold)", fit.heldout));
		t.put("Residuals", res);

		if (fit.modelChoice != null) {
			if (fit.modelChoice.placement != null) t.put(TILE_MODEL_CHOICE, modelChoice(fit, fit.modelChoice.placement));
			if (fit.modelChoice.model != null) t.put(MODEL_CHOICE, modelChoice(fit, fit.modelChoice.model));
		}
		else if (fit.candidates.size() > 1) {
			final List<List<String>> c = new ArrayList<>();
			c.add(Arrays.asList("model", "parameters", "held-out rms (px)", "after rms (px)", "inliers", "chosen / refused"));
			for (final LensFit.Candidate k : fit.candidates)
				c.add(Arrays.asList(k.degree > 0 ? k.type + " d=" + k.degree : k.type, Integer.toString(k.parameters), f3(k.heldoutRms), f3(k.afterRms), Integer
					.toString(k.inliers), k.refused != null ? k.refused : k.chosen ? "chosen" : ""));
			t.put("Model families (--model auto)", c);
		}

		final List<List<String>> off = new ArrayList<>();
		off.add(Arrays.asList("tile", "offset x", "offset y", "se x", "se y"));
		for (final String id : fit.tiles) {
			final double[] v = fit.offsets.get(id), se = fit.offsetStandardErrors.get(id);
			off.add(Arrays.asList(id, f3(v[0]), f3(v[1]), f3(se[0]), f3(se[1])));
		}
		t.put("Tile offsets (fitted)", off);

		if (analyses.bands != null) {
			for (final String dir : new String[] { BandRegression.HORIZONTAL, BandRegression.VERTICAL }) {
				final List<List<String>> b = new ArrayList<>();
				b.add(Arrays.asList("pair", dir.equals(BandRegression.HORIZONTAL) ? "rows" : "columns", "n", "slope",
					"intercept", "r2"));
				for (final BandRegression.Band band : analyses.bands)
					if (band.direction.equals(dir)) b.add(Arrays.asList(band.pair, "[" + fmt(band.start) +
						", " + fmt(band.end) + ")", Integer.toString(band.n), String.format(Locale.ROOT,
							"%.4f", band.slope), String.format(Locale.ROOT, "%.2f", band.intercept), r2(band)));
				t.put("Table 2 (" + dir + " comparison: " + (dir.equals(BandRegression.HORIZONTAL) ? "dx = slope * x + " +
					"intercept" : "dy = slope * y + intercept") + ")", b);
			}
		}
		if (sweep != null) {
			// a cell that ran off (a far centre or K of no size) is never shown as the best without saying so
			final int w = fit.model.width, h = fit.model.height;
			final OffsetSweep.Row low = OffsetSweep.best(sweep.rows), best = OffsetSweep.bestSettled(sweep.rows, w, h);
			final List<List<String>> s = new ArrayList<>();
			s.add(Arrays.asList("best cell", "dx", "dy", "K (px^-2)", "xc (px)", "yc (px)", "D (px)", "converged"));
			if (best != null) s.add(sweepRow(best == low ? "lowest objective" : "lowest objective that did not run off",
				best));
			if (low != best) s.add(sweepRow("lowest objective: ran off (not a lens)", low));
			t.put("Offset sweep", s);
		}
		return t;
	}

	/** The titles of the choice tables: the tile placement (--tile-model auto), then the lens model (--model auto). */
	static final String TILE_MODEL_CHOICE = "Tile model choice (--tile-model auto)", MODEL_CHOICE =
		"Lens model choice (--model auto)";

	/** Fewest points of a Table 2 band whose line means something (2 to 4 points fit any line, r2 near 1). */
	static final int BAND_MIN_POINTS = 5;

	/**
	 * Every candidate of one stage of the choice: its figures, the tile score that decided, and why it was
	 * chosen, refused or passed over (never a blank row).
	 */
	static List<List<String>> modelChoice(final LensFit fit, final ModelChoiceRecord.Stage stage) {
		final List<List<String>> c = new ArrayList<>();
		c.add(Arrays.asList("candidate", "tile model", "parameters", "held-out rms, capped (px)", "after rms (px)",
			"uncertainty over the tile (px rms)", "correction (px rms)", "tile score (px)", "decision"));
		{
			for (int i = 0; i < stage.candidates.size(); i++) {
				final ModelChoiceRecord.Entry e = stage.candidates.get(i);
				String after = "-";
				for (final LensFit.Candidate k : fit.candidates)
					if (stage == fit.modelChoice.model && k.type.equals(e.model) && k.degree == e.degree && Double.isFinite(
						k.afterRms)) after = f3(k.afterRms);
				final String decision = i == stage.chosen ? "chosen" : e.refused != null ? "refused: " + e.refused :
					!Double.isFinite(e.tileScorePx) ? "not scored" : e.withinNoise ?
						"within one standard error of the best, but more parameters than the chosen" :
							"tile score more than one standard error above the best";
				c.add(Arrays.asList(e.label(), e.tileModel, Integer.toString(e.parameters), dash(e.cvRmsPx), after, dash(
					e.uncertaintyRmsPx), dash(e.correctionRmsPx), dash(e.tileScorePx), decision));
			}
		}
		return c;
	}

	/** What the model-choice table's numbers mean, with the loss cap that makes held-out below after possible. */
	static String modelChoiceNote(final ModelChoiceRecord record) {
		final ModelChoiceRecord.Stage last = record.last();
		return String.format(Locale.ROOT, "Each candidate is refitted with every match of one of %d blocks of the tile " +
			"held out; its held-out rms counts each held-out residual at most at the loss cap of %.3f px (the outlier " +
			"threshold of the best-fitting candidate, so that a few gross mismatches cannot decide the choice), so it " +
			"can lie below " +
			"the after rms, which counts every inlier in full. The tile score adds twice the squared uncertainty of the " +
			"correction over the tile, which no held-out block sees: sqrt(held-out mean square + 2 x uncertainty^2).",
			record.folds, last.capPx) + (record.placement == null ? "" : " The tile model: " + record.placement.reason + ".") +
			(record.model == null ? "" : " The lens model: " + record.model.reason + ".");
	}

	/** A figure to 3 decimals, "-" where there is none (a refused candidate). */
	private static String dash(final double v) {
		return Double.isFinite(v) ? f3(v) : "-";
	}

	/** A Table 2 row's r2, or why there is none: a line through 2 to 4 points fits them without saying anything. */
	static String r2(final BandRegression.Band band) {
		if (band.n < BAND_MIN_POINTS) return "- (n < " + BAND_MIN_POINTS + ": too few points for a line)";
		return String.format(Locale.ROOT, "%.3f", band.r2);
	}

	/** The method report this tool implements, named once on the page; "the method's ..." after that. */
	static final String METHOD = "Robust Automation for Connectomics";

	static String html(final EstimateOptions o, final TrakEM2Project project, final List<TrakEM2Patch> patches,
		final Map<String, Object> result, final LensFit fit, final FourWayOverlapAnalysis analyses, final LayerEstimate.Sweep sweep,
		final EstimateFigures figures, final Map<String, List<List<String>>> tables, final ApplyPipeline.Summary applied)
	{
		final HtmlReport r = new HtmlReport("Overlap Lens: lens distortion of " + project.file.getFileName());
		final Map<?, ?> v = result.get("verdict") instanceof Map ? (Map<?, ?>) result.get("verdict") : null;
		final String decision = v == null ? "unknown" : String.valueOf(v.get("decision"));
		verdict(r, v, decision);

		r.section("Result");
		r.paragraph(String.format(Locale.ROOT, "Model %s fitted by the %s objective with %s tile placement: %s. " +
			"Residual rms %.3f px before, %.3f px after (%.3f px on held-out matches); %d of %d matches kept as inliers. " +
			"This implements the method report \"%s\" (docs/method.md in the OverlapLens repository); the files and " +
			"result.json's fields are described in docs/cli.md.", fit.model.type(), fit.objective, fit.tileModel.label(),
			describe(fit), fit.before.rms, fit.after.rms, fit.heldout == null ? Double.NaN : fit.heldout.rms, fit.inliers,
			fit.total, METHOD));
		r.paragraph(String.format(Locale.ROOT, "Written to TrakEM2 as lenscorrection.NonLinearTransform of degree %d " +
			"(max fit error %.2g px over the tile) in %d patches of corrected.xml%s.", o.fit.degree, applied.fit.maxErrorPx,
			applied.corrected.size(), applied.skipped.isEmpty() ? "" : "; " + applied.skipped.size() +
				" patches of another size left as they were"));
		r.paragraph(afterwards(decision, fitsAsWritten(result)));
		r.subsection("Where the correction moves the tile");
		r.table(Arrays.asList("point", "x (px)", "y (px)", "moved dx (px)", "moved dy (px)", "moved (px)",
			"modulo affine (px)"), corrections(fit.model));
		r.paragraph("\"moved\" is what the fitted model does to a raw pixel; most of it is an affine (a scale) that the " +
			"tile placements absorb. \"modulo affine\" is what is left after the least-squares affine over the tile: the " +
			"size the verdict compares with its uncertainty, and what corrected.xml's NonLinearTransform does (the affine " +
			"goes into the patches' placements, so the pixel size is kept; result.json's correction_affine_removed).");
		r.subsection("Warnings");
		final List<String> warnings = new ArrayList<>();
		if (result.get("warnings") instanceof List) for (final Object w : (List<?>) result.get("warnings"))
			warnings.add(String.valueOf(w));
		r.warnings(warnings);

		r.section("Tiles");
		@SuppressWarnings("unchecked")
		final Map<String, Object> in = (Map<String, Object>) result.get("input");
		@SuppressWarnings("unchecked")
		final List<Map<String, Object>> ts = (List<Map<String, Object>>) in.get("tiles");
		r.paragraph("Tiles are named by their TrakEM2 title and oid. index: the patch's position in the project " +
			"(document order), what --tiles takes; position: the patch's translation in the project (px).");
		final List<List<String>> tiles = new ArrayList<>();
		for (int i = 0; i < patches.size(); i++) {
			final TrakEM2Patch p = patches.get(i);
			final double[] a = p.affine();
			tiles.add(Arrays.asList(String.valueOf(ts.get(i).get("index")), p.oid, p.title, p.imagePath.getFileName()
				.toString(), String.format(Locale.ROOT, "(%.1f, %.1f)", a[4], a[5]), p.oWidth + " x " + p.oHeight, String
					.valueOf(ts.get(i).get("features"))));
		}
		r.table(Arrays.asList("index", "oid", "title", "file", "position (px)", "size (px)", "features"), tiles,
			java.util.Collections.<Integer> emptySet(), FOLD_ROWS, (tiles.size() - FOLD_ROWS) + " more tiles");
		residualTables(r, patches, figures);

		for (final Map.Entry<String, List<List<String>>> t : tables.entrySet()) {
			if (t.getKey().startsWith("Table 2")) continue;
			r.subsection(t.getKey());
			final List<List<String>> rows = new ArrayList<>();
			final boolean byTile = t.getValue().get(0).get(0).equals("tile");
			for (final List<String> row : t.getValue().subList(1, t.getValue().size())) {
				final List<String> named = new ArrayList<>(row);
				if (byTile) for (final TrakEM2Patch p : patches) if (p.oid.equals(row.get(0))) named.set(0, name(p));
				rows.add(named);
			}
			if (byTile) r.table(t.getValue().get(0), rows, java.util.Collections.<Integer> emptySet(), FOLD_ROWS, (rows
				.size() - FOLD_ROWS) + " more tiles");
			else r.table(t.getValue().get(0), rows);
			if (t.getKey().equals(fit.modelChoice == null ? null : fit.modelChoice.model != null ? MODEL_CHOICE :
				TILE_MODEL_CHOICE)) r.paragraph(modelChoiceNote(fit.modelChoice));
		}
		r.subsection("Correlation of the model parameters");
		final List<String> head = new ArrayList<>();
		head.add("");
		head.addAll(Arrays.asList(fit.model.reportNames()));
		final List<List<String>> corr = new ArrayList<>();
		for (int i = 0; i < fit.modelCorrelation.length; i++) {
			final List<String> row = new ArrayList<>();
			row.add(fit.model.reportNames()[i]);
			for (final double c : fit.modelCorrelation[i]) row.add(String.format(Locale.ROOT, "%.3f", c));
			corr.add(row);
		}
		r.table(head, corr);
		r.paragraph(String.format(Locale.ROOT, "Condition number of the normalised Jacobian: %.3g; residual sigma per " +
			"coordinate: %.3f px.", fit.conditionNumber, fit.residualSigma));
		r.paragraph(String.format(Locale.ROOT, "Standard error of the correction over the whole tile, modulo an affine " +
			"(%d x %d grid, from the covariance): rms %.3f px, max %.3f px.", fit.correctionUncertainty.nx,
			fit.correctionUncertainty.ny, fit.correctionUncertainty.rms, fit.correctionUncertainty.max));

		r.section("The method's analyses (Figure 1, Table 2)");
		if (analyses.patches == null) r.paragraph("Not run: " + analyses.note);
		else {
			r.paragraph(String.format(Locale.ROOT, "4-way overlap of %s, %.0f x %.0f px, matched with w = %s px " +
				"and t = %s. dx, dy = fixed tile's point minus the other's, after the offsets (patch_stats.csv, " +
				"band_regression.csv).", regionTiles(analyses, patches), analyses.region.rect(0).width(), analyses.region
					.rect(0).height(),
				fmt(o.analysisWindow), fmt(o.norm)));
			figure(r, figures, "figure1_patch_stats.png");
			for (final Map.Entry<String, List<List<String>>> t : tables.entrySet()) {
				if (!t.getKey().startsWith("Table 2")) continue;
				r.subsection(t.getKey().replace("Table 2", "The method's Table 2"));
				final List<List<String>> rows = new ArrayList<>();
				for (final List<String> row : t.getValue().subList(1, t.getValue().size())) {
					final List<String> named = new ArrayList<>(row);
					named.set(0, pairName(row.get(0), patches));
					rows.add(named);
				}
				r.table(t.getValue().get(0), rows);
			}
			r.paragraph(table2(analyses.bands, decision));
		}

		r.section("Residuals and the correction");
		for (final String f : new String[] { "residuals_before.png", "residuals_after.png", "residual_vs_radius.png",
			"correction_magnitude.png", "correction_uncertainty.png", "correction_field.png" })
			figure(r, figures, f);
		if (sweep != null) {
			r.section("The method's offset sweep (Figures 2-5)");
			final String ranOff = OffsetSweep.ranOffWarning(sweep.rows, fit.model.width, fit.model.height);
			if (ranOff != null) r.warnings(java.util.Collections.singletonList(ranOff));
			figure(r, figures, "sweep.png");
		}

		r.section("Inputs");
		final List<List<String>> files = new ArrayList<>();
		files.add(Arrays.asList(project.file.toAbsolutePath().toString(), String.valueOf(in.get("project_sha256"))));
		for (int i = 0; i < patches.size(); i++)
			files.add(Arrays.asList(patches.get(i).imagePath.toAbsolutePath().toString() + " (" + name(patches.get(i)) +
				")", String.valueOf(ts.get(i).get("image_sha256"))));
		r.table(Arrays.asList("file", "sha256"), files);
		@SuppressWarnings("unchecked")
		final List<Map<String, Object>> ps = (List<Map<String, Object>>) in.get("pairs");
		final List<List<String>> pairs = new ArrayList<>();
		for (final Map<String, Object> p : ps) {
			final double[] e = (double[]) p.get("translation_estimate");
			pairs.add(Arrays.asList(pairName(String.valueOf(p.get("pair")), patches), String.valueOf(p.get("kind")), String
				.format(Locale.ROOT, "(%+.2f, %+.2f)", e[0], e[1]), String.valueOf(p.get("translation_support")), String
					.valueOf(p.get("matches"))));
		}
		r.table(Arrays.asList("pair", "overlap", "translation pre-estimate (px)", "votes", "matches (w)"), pairs);

		r.section("Options");
		final List<List<String>> opts = new ArrayList<>();
		for (final Map.Entry<String, Object> e : o.toMap().entrySet())
			opts.add(Arrays.asList(e.getKey(), String.valueOf(e.getValue())));
		r.table(Arrays.asList("option", "value"), opts);
		r.section("Reproduce");
		final Reproduce again = Reproduce.of(o.commandLine);
		r.paragraph(again.how);
		r.code(again.line);
		r.footer(footer(result));
		return r.toHtml();
	}

	/** The verdict box: result.json's verdict, with a headline that says what it means for the project. */
	static void verdict(final HtmlReport r, final Map<?, ?> v, final String decision) {
		if (v == null) {
			r.verdict("unknown", "this result.json has no verdict", java.util.Collections.<String> emptyList(), null);
			return;
		}
		final List<String> reasons = new ArrayList<>();
		if (v.get("reasons") instanceof List) for (final Object x : (List<?>) v.get("reasons")) reasons.add(String
			.valueOf(x));
		final double max = v.get("correction_max_px") instanceof Number ? ((Number) v.get("correction_max_px"))
			.doubleValue() : Double.NaN;
		final String headline;
		switch (decision) {
			case "apply":
				headline = String.format(Locale.ROOT, "the correction (%.3f px at most over the tile, modulo an affine) " +
					"is significant: use it.", max);
				break;
			case "no_distortion":
				headline = String.format(Locale.ROOT, "no distortion worth correcting (%.3f px at most over the tile, " +
					"modulo an affine): leave the project as it is.", max);
				break;
			case "insufficient_data":
				headline = "these overlaps cannot tell this correction from a wrong one: do not apply it.";
				break;
			case "misfit":
				headline = "this model does not fit the matches (another fits them much closer, or the residuals are far " +
					"above the noise): its correction is biased, do not apply it.";
				break;
			case "prior_holds":
				headline = "the prior calibration (--prior) still holds: these overlaps measure no change of the lens.";
				break;
			case "drifted":
				headline = String.format(Locale.ROOT, "the lens drifted from the prior calibration (--prior): use the " +
					"updated correction (%.3f px at most over the tile, modulo an affine).", max);
				break;
			case "prior_contradicted":
				headline = "these overlaps contradict the prior calibration (--prior): another camera or a changed set-up?";
				break;
			default:
				headline = "unknown decision";
		}
		r.verdict(decision, headline, reasons, v.get("next_step") == null ? null : String.valueOf(v.get("next_step")));
	}

	/**
	 * "the tiles now fit to X px (as written in corrected.xml)", X the inlier matches' rms distance measured
	 * through corrected.xml's transforms and placements (result.json's corrected_project), or null when the
	 * placements were not all written (then the tiles are where the project had them).
	 */
	static String fitsAsWritten(final Map<String, Object> result) {
		final Object cp = result.get("corrected_project");
		if (!(cp instanceof Map) || !"fitted".equals(((Map<?, ?>) cp).get("placements"))) return null;
		final Object x = ((Map<?, ?>) cp).get("inlier_rms_px"), raw = ((Map<?, ?>) cp).get("raw_inlier_rms_px");
		if (!(x instanceof Number) || !Double.isFinite(((Number) x).doubleValue())) return null;
		return String.format(Locale.ROOT, "the tiles now fit to %.2f px (as written in corrected.xml%s)", ((Number) x)
			.doubleValue(), raw instanceof Number ? String.format(Locale.ROOT, "; %.2f px in the input project", ((Number) raw)
				.doubleValue()) : "");
	}

	/**
	 * What to do with corrected.xml, following the verdict: "re-running the montage is optional" only for apply
	 * with the fitted placements written ({@link #fitsAsWritten}, null when they were not).
	 */
	static String afterwards(final String decision, final String fitsAsWritten) {
		switch (decision) {
			case "apply":
				if (fitsAsWritten != null) return "Use corrected.xml: " + fitsAsWritten + "; re-running the montage is " +
					"optional.";
				return "corrected.xml keeps the project's tile positions: open it in TrakEM2 and run the montage alignment.";
			case "no_distortion":
				return "corrected.xml was written all the same, but its correction is below what a user can see: keep " +
					"working with the original project.";
			case "insufficient_data":
				return "corrected.xml was written all the same, but do not use it: its correction is not supported by " +
					"these data (see the verdict's next step).";
			case "misfit":
				return "corrected.xml was written all the same, but do not use it: its correction is biased (see the " +
					"verdict's next step for the model that fits).";
			case "prior_holds":
			case "drifted":
				return "Use corrected.xml: it carries the " + ("drifted".equals(decision) ? "updated" : "prior's") +
					" correction" + (fitsAsWritten == null ? "." : "; " + fitsAsWritten + ".");
			case "prior_contradicted":
				return "corrected.xml was written all the same, but do not use it before checking the prior (see the " +
					"verdict's next step).";
			default:
				return "This result.json has no verdict: judge the correction by its uncertainty below before using " +
					"corrected.xml.";
		}
	}

	/** The correction at the corners, the edge midpoints and the middle: raw displacement and modulo affine. */
	static List<List<String>> corrections(final LensModel model) {
		final int w = model.width, h = model.height;
		final double[][] affine = FieldError.displacementAffine(model, w, h, CorrectionUncertainty.GRID);
		final double[] c = new double[2];
		final String[] names = { "top left", "top middle", "top right", "left middle", "middle", "right middle",
			"bottom left", "bottom middle", "bottom right" };
		final List<List<String>> rows = new ArrayList<>();
		for (int j = 0, k = 0; j < 3; j++) for (int i = 0; i < 3; i++, k++) {
			final double[] p = { (w - 1) * i / 2.0, (h - 1) * j / 2.0 };
			model.apply(p[0], p[1], c);
			final double dx = c[0] - p[0], dy = c[1] - p[1];
			final double rx = dx - FieldError.evaluate(affine[0], p), ry = dy - FieldError.evaluate(affine[1], p);
			rows.add(Arrays.asList(names[k], fmt(p[0]), fmt(p[1]), f3(dx), f3(dy), f3(Math.hypot(dx, dy)), f3(Math.hypot(
				rx, ry))));
		}
		return rows;
	}

	/**
	 * Per tile and per pair: the matches' montage disagreement before and after (median, p95), the rows whose
	 * after-median is more than twice the whole layer's highlighted, so a bad tile stands out.
	 */
	private static void residualTables(final HtmlReport r, final List<TrakEM2Patch> patches,
		final EstimateFigures figures)
	{
		final List<PointMatch> m = figures.matches;
		if (m == null || m.isEmpty()) return;
		final Map<String, String> names = new LinkedHashMap<>();
		for (final TrakEM2Patch p : patches) names.put(p.oid, name(p));
		final Map<String, List<Integer>> byTile = new LinkedHashMap<>(), byPair = new LinkedHashMap<>();
		for (final TrakEM2Patch p : patches) byTile.put(p.oid, new ArrayList<>());
		for (int i = 0; i < m.size(); i++) {
			final PointMatch q = m.get(i);
			byTile.computeIfAbsent(q.tileA, k -> new ArrayList<>()).add(i);
			byTile.computeIfAbsent(q.tileB, k -> new ArrayList<>()).add(i);
			byPair.computeIfAbsent(q.tileA + "\t" + q.tileB, k -> new ArrayList<>()).add(i);
		}
		final double all = new ResidualStats(figures.after).median;
		r.subsection("Residuals per tile and per pair");
		r.paragraph(String.format(Locale.ROOT, "Each match's disagreement in the montage (px), all matches (outliers " +
			"included), before the correction (offsets only) and after it. Highlighted: an after-median above twice the " +
			"layer's (%.3f px), a tile or pair to look at.", all));
		final java.util.Set<Integer> highTiles = new java.util.HashSet<>(), highPairs = new java.util.HashSet<>();
		final List<List<String>> t = new ArrayList<>();
		for (final Map.Entry<String, List<Integer>> e : byTile.entrySet()) {
			if (residualRow(t, names.getOrDefault(e.getKey(), e.getKey()), e.getValue(), figures, all))
				highTiles.add(t.size() - 1);
		}
		worstFirst(t, highTiles);
		final List<String> head = Arrays.asList("", "matches", "before median", "before p95", "after median",
			"after p95");
		final List<String> tileHead = new ArrayList<>(head);
		tileHead.set(0, "tile");
		r.table(tileHead, t, highTiles, FOLD_ROWS, (t.size() - FOLD_ROWS) + " more tiles, by after median");
		final List<List<String>> p = new ArrayList<>();
		for (final Map.Entry<String, List<Integer>> e : byPair.entrySet()) {
			final String[] ab = e.getKey().split("\t");
			if (residualRow(p, names.getOrDefault(ab[0], ab[0]) + " - " + names.getOrDefault(ab[1], ab[1]), e.getValue(),
				figures, all)) highPairs.add(p.size() - 1);
		}
		worstFirst(p, highPairs);
		final List<String> pairHead = new ArrayList<>(head);
		pairHead.set(0, "pair");
		r.table(pairHead, p, highPairs, FOLD_ROWS, (p.size() - FOLD_ROWS) + " more pairs, by after median");
	}

	/** Rows of a per-tile or per-pair table shown open; past this many, sorted worst first and the rest folded. */
	static final int FOLD_ROWS = 20;

	/**
	 * A table longer than {@link #FOLD_ROWS}: its rows sorted by after median (column 4), worst first (ties and
	 * tiles without matches in their order), the highlighted indices following their rows. Shorter ones keep the
	 * project's order.
	 */
	static void worstFirst(final List<List<String>> rows, final java.util.Set<Integer> high) {
		if (rows.size() <= FOLD_ROWS) return;
		final List<Integer> order = new ArrayList<>();
		for (int i = 0; i < rows.size(); i++) order.add(i);
		final java.util.function.ToDoubleFunction<Integer> key = i -> {
			try {
				final double v = Double.parseDouble(rows.get(i).get(4));
				return Double.isNaN(v) ? Double.NEGATIVE_INFINITY : v;
			}
			catch (final NumberFormatException e) {
				return Double.NEGATIVE_INFINITY;
			}
		};
		order.sort((a, b) -> Double.compare(key.applyAsDouble(b), key.applyAsDouble(a)));
		final List<List<String>> sorted = new ArrayList<>();
		final java.util.Set<Integer> moved = new java.util.HashSet<>();
		for (int k = 0; k < order.size(); k++) {
			sorted.add(rows.get(order.get(k)));
			if (high.contains(order.get(k))) moved.add(k);
		}
		rows.clear();
		rows.addAll(sorted);
		high.clear();
		high.addAll(moved);
	}

	/** Adds the row; true when its after-median stands out (twice the layer's). */
	private static boolean residualRow(final List<List<String>> rows, final String name, final List<Integer> idx,
		final EstimateFigures figures, final double all)
	{
		final double[] b = new double[idx.size()], a = new double[idx.size()];
		for (int i = 0; i < b.length; i++) {
			b[i] = figures.before[idx.get(i)];
			a[i] = figures.after[idx.get(i)];
		}
		final ResidualStats sb = new ResidualStats(b), sa = new ResidualStats(a);
		rows.add(Arrays.asList(name, Integer.toString(b.length), f3(sb.median), f3(sb.p95), f3(sa.median), f3(sa.p95)));
		return b.length > 0 && sa.median > 2 * all;
	}

	/** The method's Table 2 in a sentence: do the pairs disagree in proportion to position? */
	static String table2(final List<BandRegression.Band> bands, final String decision) {
		int n = 0, significant = 0;
		final List<Double> slopes = new ArrayList<>();
		for (final BandRegression.Band b : bands) {
			// a line through 2 to 4 points fits them (r2 near 1) without saying anything
			if (!Double.isFinite(b.slope) || b.n < BAND_MIN_POINTS) continue;
			n++;
			slopes.add(Math.abs(b.slope));
			if (Double.isFinite(b.slopeStdError) && Math.abs(b.slope) > 3 * b.slopeStdError) significant++;
		}
		if (n == 0) return "How to read Table 2: each row fits the pair's difference against position in one band. " +
			"No band here has the 5 matches a slope needs (the 4-way overlap is too small): it says nothing.";
		java.util.Collections.sort(slopes);
		final double median = slopes.get(slopes.size() / 2);
		final String reading = String.format(Locale.ROOT, "How to read Table 2: each row fits the pair's difference " +
			"(dx across horizontal bands, dy across vertical ones) against position. Without distortion the difference " +
			"is a constant (slope 0); a radial distortion makes it grow across the overlap, the slope being the two " +
			"tiles' difference in local magnification. Here %d of the %d bands with 5 or more matches have a slope beyond 3 " +
			"standard errors; their median |slope| is %.2g px per px (%.2f px over 100 px).", significant, n, median, 100 *
				median);
		final boolean trend = significant * 2 >= n;
		if (decision.equals("apply")) return reading + (trend ? " That is the distortion the fit measured." :
			" Most bands show no trend on their own: the fit over all overlaps sees more than these small bands.");
		return reading + (trend ? " The bands trend although the verdict is " + decision + ": compare with the " +
			"uncertainty map before concluding." : " No trend beyond noise, as the verdict says.");
	}

	private static String regionTiles(final FourWayOverlapAnalysis a, final List<TrakEM2Patch> patches) {
		final List<String> n = new ArrayList<>();
		for (int k = 0; k < a.region.tiles().size(); k++) n.add(name(patches.get(a.region.index(k))));
		return String.join(", ", n);
	}

	/** "title (oid N)": the one way tiles are named ({@link TileName}). */
	static String name(final TrakEM2Patch p) {
		return TileName.of(p);
	}

	/** A pair label such as "T0T1" or "T0,T1" (indices into the chosen tiles) with the tiles named. */
	static String pairName(final String label, final List<TrakEM2Patch> patches) {
		final java.util.regex.Matcher m = java.util.regex.Pattern.compile("T(\\d+)").matcher(label);
		final List<String> names = new ArrayList<>();
		while (m.find()) {
			final int i = Integer.parseInt(m.group(1));
			if (i >= patches.size()) return label;
			names.add(name(patches.get(i)));
		}
		return names.isEmpty() ? label : String.join(" - ", names);
	}

	/**
	 * The software that wrote the page: result.json's software {name, version, commit} (what --version
	 * prints), or, for a result.json from before that key, the software running now.
	 */
	static String footer(final Map<String, Object> result) {
		if (result.get("software") instanceof Map) {
			final Map<?, ?> s = (Map<?, ?>) result.get("software");
			return "Written by " + s.get("name") + " " + s.get("version") + (s.get("commit") == null ? "" : " (commit " + s
				.get("commit") + ")") + ".";
		}
		return "Written by " + Software.running().describe() + ".";
	}

	/** The model's parameters with their standard errors, e.g. "K = 2.001e-11 +- 4e-15, xc = ...". */
	static String describe(final LensFit fit) {
		final String[] names = fit.model.reportNames();
		final StringBuilder sb = new StringBuilder();
		for (int i = 0; i < names.length; i++) {
			if (i > 0) sb.append(", ");
			sb.append(names[i]).append(" = ").append(String.format(Locale.ROOT, "%.4g", fit.modelValues[i]));
			if (fit.modelStandardErrors != null && i < fit.modelStandardErrors.length)
				sb.append(String.format(Locale.ROOT, " +- %.2g", fit.modelStandardErrors[i]));
			sb.append(unit(names[i]));
		}
		return sb.toString();
	}

	/** The unit of a reported parameter, with a leading space ("" where it has none or is unknown). */
	static String unit(final String name) {
		switch (name) {
			case "K":
			case "K1":
				return " px^-2";
			case "K2":
				return " px^-4";
			case "xc":
			case "yc":
				return " px";
			default:
				return "";
		}
	}

	/** An option's or a cell's value as typed: whole numbers without a decimal point, else 4 digits. */
	static String fmt(final double v) {
		return NumberText.integerOrSignificant(v, 4);
	}

	private static void figure(final HtmlReport r, final EstimateFigures figures, final String file) {
		if (figures.images.containsKey(file)) r.figure(figures.png(file), figures.captions.get(file) + " (" +
			file + ")");
	}

	private static List<String> sweepRow(final String what, final OffsetSweep.Row c) {
		return Arrays.asList(what, fmt(c.dx), fmt(c.dy), g(c.k), f3(c.xc), f3(c.yc), String.format(Locale.ROOT, "%.4f",
			c.d), Boolean.toString(c.converged));
	}

	private static List<String> stats(final String name, final ResidualStats s) {
		return Arrays.asList(name, Integer.toString(s.count), f3(s.rms), f3(s.median), f3(s.p95), f3(s.max));
	}

	private static String f3(final double v) {
		return NumberText.fixed(v, 3);
	}

	private static String g(final double v) {
		return NumberText.significant(v, 4);
	}
}
