package org.overlaplens.report;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.overlaplens.fit.LensFit;
import org.overlaplens.fit.OffsetSweep;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2Project;
import org.overlaplens.util.NumberText;
import org.overlaplens.util.Software;

/**
 * report.html of an estimate run: the verdict first, then the model with its uncertainty and units, where the
 * correction moves the tile, the tiles (title, oid, index, file, position) with their residuals before and
 * after, the method's Figure 1 and Table 2 with a reading, the figures, the sweep, inputs with checksums,
 * every option, and the command that reproduces the run. The tables come from {@link ReportTables}, the
 * words on the verdict from {@link VerdictText}.
 */
public final class EstimateReport {

	private EstimateReport() {}

	/** The method report this tool implements, named once on the page; "the method's ..." after that. */
	static final String METHOD = "Robust Automation for Connectomics";

	/** The page: {@code tables} as {@link ReportTables#tables} made them, the figures embedded. */
	public static String html(final EstimateRun run, final EstimateFigures figures,
		final Map<String, List<List<String>>> tables)
	{
		final TrakEM2Project project = run.project;
		final List<TrakEM2Patch> patches = run.patches;
		final Map<String, Object> result = run.result;
		final LensFit fit = run.fit;
		final EstimateRun.Analyses analyses = run.analyses;
		final EstimateRun.Sweep sweep = run.sweep;
		final EstimateRun.Settings o = run.settings;
		final HtmlReport r = new HtmlReport("Overlap Lens: lens distortion of " + project.file.getFileName());
		final Map<?, ?> v = result.get("verdict") instanceof Map ? (Map<?, ?>) result.get("verdict") : null;
		final String decision = v == null ? "unknown" : String.valueOf(v.get("decision"));
		VerdictText.verdict(r, v, decision);

		r.section("Result");
		r.paragraph(String.format(Locale.ROOT, "Model %s fitted by the %s objective with %s tile placement: %s. " +
			"Residual rms %.3f px before, %.3f px after (%.3f px on held-out matches); %d of %d matches kept as inliers. " +
			"This implements the method report \"%s\" (docs/method.md in the OverlapLens repository); the files and " +
			"result.json's fields are described in docs/cli.md.", fit.model.type(), fit.objective, fit.tileModel.label(),
			ModelText.describe(fit), fit.before.rms, fit.after.rms, fit.heldout == null ? Double.NaN : fit.heldout.rms, fit.inliers,
			fit.total, METHOD));
		r.paragraph(String.format(Locale.ROOT, "Written to TrakEM2 as lenscorrection.NonLinearTransform of degree %d " +
			"(max fit error %.2g px over the tile) in %d patches of corrected.xml%s.", o.degree, run.written.maxFitErrorPx,
			run.written.corrected, run.written.skipped == 0 ? "" : "; " + run.written.skipped +
				" patches of another size left as they were"));
		r.paragraph(VerdictText.afterwards(decision, VerdictText.fitsAsWritten(result)));
		r.subsection("Where the correction moves the tile");
		r.table(Arrays.asList("point", "x (px)", "y (px)", "moved dx (px)", "moved dy (px)", "moved (px)",
			"modulo affine (px)"), ReportTables.corrections(fit.model));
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
			java.util.Collections.<Integer> emptySet(), ResidualTables.FOLD_ROWS, (tiles.size() - ResidualTables.FOLD_ROWS) + " more tiles");
		ResidualTables.residualTables(r, run, figures);

		for (final Map.Entry<String, List<List<String>>> t : tables.entrySet()) {
			if (t.getKey().startsWith("Table 2")) continue;
			r.subsection(t.getKey());
			final List<List<String>> rows = new ArrayList<>();
			final boolean byTile = t.getValue().get(0).get(0).equals("tile");
			for (final List<String> row : t.getValue().subList(1, t.getValue().size())) {
				final List<String> named = new ArrayList<>(row);
				if (byTile) named.set(0, run.nameOf(row.get(0)));
				rows.add(named);
			}
			if (byTile) r.table(t.getValue().get(0), rows, java.util.Collections.<Integer> emptySet(), ResidualTables.FOLD_ROWS, (rows
				.size() - ResidualTables.FOLD_ROWS) + " more tiles");
			else r.table(t.getValue().get(0), rows);
			if (t.getKey().equals(fit.modelChoice == null ? null : fit.modelChoice.model != null ?
				ReportTables.MODEL_CHOICE : ReportTables.TILE_MODEL_CHOICE)) r.paragraph(ReportTables.modelChoiceNote(
					fit.modelChoice));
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
				"band_regression.csv).", regionTiles(run), analyses.region.rect(0).width(), analyses.region
					.rect(0).height(),
				NumberText.asTyped(o.analysisWindow), NumberText.asTyped(o.norm)));
			figure(r, figures, "figure1_patch_stats.png");
			for (final Map.Entry<String, List<List<String>>> t : tables.entrySet()) {
				if (!t.getKey().startsWith("Table 2")) continue;
				r.subsection(t.getKey().replace("Table 2", "The method's Table 2"));
				final List<List<String>> rows = new ArrayList<>();
				for (final List<String> row : t.getValue().subList(1, t.getValue().size())) {
					final List<String> named = new ArrayList<>(row);
					named.set(0, pairName(row.get(0), run.tileNames));
					rows.add(named);
				}
				r.table(t.getValue().get(0), rows);
			}
			r.paragraph(VerdictText.table2(analyses.bands, decision));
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
			files.add(Arrays.asList(patches.get(i).imagePath.toAbsolutePath().toString() + " (" + run.tileNames.get(i) +
				")", String.valueOf(ts.get(i).get("image_sha256"))));
		r.table(Arrays.asList("file", "sha256"), files);
		@SuppressWarnings("unchecked")
		final List<Map<String, Object>> ps = (List<Map<String, Object>>) in.get("pairs");
		final List<List<String>> pairs = new ArrayList<>();
		for (final Map<String, Object> p : ps) {
			final double[] e = (double[]) p.get("translation_estimate");
			pairs.add(Arrays.asList(pairName(String.valueOf(p.get("pair")), run.tileNames), String.valueOf(p.get("kind")), String
				.format(Locale.ROOT, "(%+.2f, %+.2f)", e[0], e[1]), String.valueOf(p.get("translation_support")), String
					.valueOf(p.get("matches"))));
		}
		r.table(Arrays.asList("pair", "overlap", "translation pre-estimate (px)", "votes", "matches (w)"), pairs);

		r.section("Options");
		final List<List<String>> opts = new ArrayList<>();
		for (final Map.Entry<String, Object> e : o.options.entrySet())
			opts.add(Arrays.asList(e.getKey(), String.valueOf(e.getValue())));
		r.table(Arrays.asList("option", "value"), opts);
		r.section("Reproduce");
		r.paragraph(o.reproduceHow);
		r.code(o.reproduceLine);
		r.footer(footer(result));
		return r.toHtml();
	}

	private static String regionTiles(final EstimateRun run) {
		final List<String> n = new ArrayList<>();
		final EstimateRun.Analyses a = run.analyses;
		for (int k = 0; k < a.region.tiles().size(); k++) n.add(run.tileNames.get(a.region.index(k)));
		return String.join(", ", n);
	}

	/**
	 * A pair label such as "T0T1" or "T0,T1" (indices into the chosen tiles) with the tiles named ({@code names}
	 * in the chosen tiles' order).
	 */
	public static String pairName(final String label, final List<String> tileNames) {
		final java.util.regex.Matcher m = java.util.regex.Pattern.compile("T(\\d+)").matcher(label);
		final List<String> names = new ArrayList<>();
		while (m.find()) {
			final int i = Integer.parseInt(m.group(1));
			if (i >= tileNames.size()) return label;
			names.add(tileNames.get(i));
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

	private static void figure(final HtmlReport r, final EstimateFigures figures, final String file) {
		if (figures.images.containsKey(file)) r.figure(figures.png(file), figures.captions.get(file) + " (" +
			file + ")");
	}
}
