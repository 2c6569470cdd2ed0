package org.overlaplens.pipeline;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.overlaplens.analysis.BandRegression;
import org.overlaplens.fit.LensFit;
import org.overlaplens.fit.OffsetSweep;
import org.overlaplens.fit.ResidualStats;
import org.overlaplens.report.HtmlReport;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2Project;
import org.overlaplens.util.NumberText;

/**
 * report.html of an estimate run and the tables it shares with Fiji's results tables: inputs with checksums,
 * every option, the model with its uncertainty, residuals, the report's Figure 1 and Table 2, the sweep,
 * warnings, and the command that reproduces the run.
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
			model.add(Arrays.asList(names[i], g(fit.modelValues[i]), fit.modelStandardErrors == null ? "" : g(
				fit.modelStandardErrors[i])));
		t.put("Model (" + fit.model.type() + ")", model);

		final List<List<String>> res = new ArrayList<>();
		res.add(Arrays.asList("residual (px)", "n", "rms", "median", "p95", "max"));
		res.add(stats("before (offsets only)", fit.before));
		res.add(stats("after (inliers)", fit.after));
		if (fit.heldout != null) res.add(stats("held out (k-fold)", fit.heldout));
		t.put("Residuals", res);

		if (fit.candidates.size() > 1) {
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
							"%.4f", band.slope), String.format(Locale.ROOT, "%.2f", band.intercept), String.format(Locale.ROOT,
								"%.3f", band.r2)));
				t.put("Table 2 (" + dir + " comparison: " + (dir.equals(BandRegression.HORIZONTAL) ? "dx = slope * x + " +
					"intercept" : "dy = slope * y + intercept") + ")", b);
			}
		}
		if (sweep != null) {
			final OffsetSweep.Row best = OffsetSweep.best(sweep.rows);
			final List<List<String>> s = new ArrayList<>();
			s.add(Arrays.asList("best cell", "dx", "dy", "K", "xc", "yc", "D", "converged"));
			s.add(Arrays.asList("lowest objective", fmt(best.dx), fmt(best.dy), g(best.k),
				f3(best.xc), f3(best.yc), String.format(Locale.ROOT, "%.4f", best.d), Boolean.toString(best.converged)));
			t.put("Offset sweep", s);
		}
		return t;
	}

	static String html(final EstimateOptions o, final TrakEM2Project project, final List<TrakEM2Patch> patches,
		final Map<String, Object> result, final LensFit fit, final FourWayOverlapAnalysis analyses, final LayerEstimate.Sweep sweep,
		final EstimateFigures figures, final Map<String, List<List<String>>> tables, final ApplyPipeline.Summary applied)
	{
		final HtmlReport r = new HtmlReport("Overlap Lens: lens distortion of " + project.file.getFileName());
		r.section("Result");
		r.paragraph(String.format(Locale.ROOT, "Model %s fitted by the %s objective with %s tile placement: %s. " +
			"Residual rms %.3f px before, %.3f px after (%.3f px on held-out matches); %d of %d matches kept as inliers.",
			fit.model.type(), fit.objective, fit.tileModel.label(), describe(fit), fit.before.rms,
			fit.after.rms, fit.heldout == null ? Double.NaN : fit.heldout.rms, fit.inliers, fit.total));
		r.paragraph(String.format(Locale.ROOT, "Written to TrakEM2 as lenscorrection.NonLinearTransform of degree %d " +
			"(max fit error %.2g px over the tile) in %d patches of corrected.xml%s.", o.fit.degree, applied.fit.maxErrorPx,
			applied.corrected.size(), applied.skipped.isEmpty() ? "" : "; " + applied.skipped.size() +
				" patches of another size left as they were"));
		r.paragraph("corrected.xml keeps the project's tile positions (the fitted ones are in result.json, offsets): " +
			"open it in TrakEM2 and run the montage alignment, which now starts from tiles that fit.");
		r.subsection("Warnings");
		final List<String> warnings = new ArrayList<>();
		if (result.get("warnings") instanceof List) for (final Object w : (List<?>) result.get("warnings"))
			warnings.add(String.valueOf(w));
		r.warnings(warnings);
		for (final Map.Entry<String, List<List<String>>> t : tables.entrySet()) {
			if (t.getKey().startsWith("Table 2")) continue;
			r.subsection(t.getKey());
			r.table(t.getValue().get(0), t.getValue().subList(1, t.getValue().size()));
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

		r.section("The report's analyses");
		if (analyses.patches == null) r.paragraph(analyses.note);
		else {
			r.paragraph(String.format(Locale.ROOT, "4-way overlap of tiles %s, %.0f x %.0f px, matched with w = %s px " +
				"and t = %s. dx, dy = fixed tile's point minus the other's, after the offsets (patch_stats.csv, " +
				"band_regression.csv).", String.join(", ", analyses.region.tiles().stream().map(x -> x.id).toArray(
					String[]::new)), analyses.region.rect(0).width(), analyses.region.rect(0).height(), fmt(
						o.analysisWindow), fmt(o.norm)));
			figure(r, figures, "figure1_patch_stats.png");
			for (final Map.Entry<String, List<List<String>>> t : tables.entrySet()) {
				if (!t.getKey().startsWith("Table 2")) continue;
				r.subsection(t.getKey());
				r.table(t.getValue().get(0), t.getValue().subList(1, t.getValue().size()));
			}
		}

		r.section("Residuals and the correction");
		for (final String f : new String[] { "residuals_before.png", "residuals_after.png", "residual_vs_radius.png",
			"correction_field.png" })
			figure(r, figures, f);
		if (sweep != null) {
			r.section("The report's offset sweep");
			figure(r, figures, "sweep.png");
		}

		r.section("Inputs");
		@SuppressWarnings("unchecked")
		final Map<String, Object> in = (Map<String, Object>) result.get("input");
		final List<List<String>> files = new ArrayList<>();
		files.add(Arrays.asList(project.file.toString(), String.valueOf(in.get("project_sha256"))));
		@SuppressWarnings("unchecked")
		final List<Map<String, Object>> ts = (List<Map<String, Object>>) in.get("tiles");
		for (int i = 0; i < patches.size(); i++)
			files.add(Arrays.asList(patches.get(i).imagePath.toString() + " (patch " + patches.get(i).oid + ", index " + ts
				.get(i).get("index") + ", " + ts.get(i).get("features") + " features)", String.valueOf(ts.get(i).get(
					"image_sha256"))));
		r.table(Arrays.asList("file", "sha256"), files);
		@SuppressWarnings("unchecked")
		final List<Map<String, Object>> ps = (List<Map<String, Object>>) in.get("pairs");
		final List<List<String>> pairs = new ArrayList<>();
		for (final Map<String, Object> p : ps) {
			final double[] e = (double[]) p.get("translation_estimate");
			pairs.add(Arrays.asList(String.valueOf(p.get("pair")), String.valueOf(p.get("kind")), String.format(Locale.ROOT,
				"(%+.2f, %+.2f)", e[0], e[1]), String.valueOf(p.get("translation_support")), String.valueOf(p.get(
					"matches"))));
		}
		r.table(Arrays.asList("pair", "overlap", "translation pre-estimate (px)", "votes", "matches (w)"), pairs);

		r.section("Options");
		final List<List<String>> opts = new ArrayList<>();
		for (final Map.Entry<String, Object> e : o.toMap().entrySet())
			opts.add(Arrays.asList(e.getKey(), String.valueOf(e.getValue())));
		r.table(Arrays.asList("option", "value"), opts);
		r.section("Reproduce");
		r.code(String.join(" ", quoteAll(o.commandLine)));
		return r.toHtml();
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
		}
		return sb.toString();
	}

	/** An option's or a cell's value as typed: whole numbers without a decimal point, else 4 digits. */
	static String fmt(final double v) {
		return NumberText.integerOrSignificant(v, 4);
	}

	private static void figure(final HtmlReport r, final EstimateFigures figures, final String file) {
		if (figures.images.containsKey(file)) r.figure(figures.images.get(file), figures.captions.get(file) + " (" +
			file + ")");
	}

	private static List<String> quoteAll(final List<String> args) {
		final List<String> out = new ArrayList<>();
		for (final String a : args) out.add(a.matches("[A-Za-z0-9_./:=,+-]+") ? a : "'" + a.replace("'", "'\\''") + "'");
		return out;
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
