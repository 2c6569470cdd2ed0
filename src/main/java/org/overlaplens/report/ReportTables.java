package org.overlaplens.report;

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
import org.overlaplens.model.FieldError;
import org.overlaplens.model.LensModel;
import org.overlaplens.util.NumberText;

/**
 * The tables of an estimate run, shared by report.html and Fiji's results tables (as rows of text, the first
 * the header): the model with its standard errors and units, the residuals, the model choice, the fitted
 * offsets, the method's Table 2 and the sweep's best cell; and where the correction moves the tile.
 */
public final class ReportTables {

	private ReportTables() {}

	/** Table title -> rows (first row = header), in report order. */
	public static Map<String, List<List<String>>> tables(final LensFit fit, final EstimateRun.Analyses analyses,
		final EstimateRun.Sweep sweep)
	{
		final Map<String, List<List<String>>> t = new LinkedHashMap<>();
		final List<List<String>> model = new ArrayList<>();
		model.add(Arrays.asList("parameter", "value", "standard error"));
		final String[] names = fit.model.reportNames();
		for (int i = 0; i < names.length; i++)
			model.add(Arrays.asList(names[i] + ModelText.unit(names[i]).replaceFirst("^ (.+)$", " ($1)"), g(fit.modelValues[i]),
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
					if (band.direction.equals(dir)) b.add(Arrays.asList(band.pair, "[" + NumberText.asTyped(band.start) +
						", " + NumberText.asTyped(band.end) + ")", Integer.toString(band.n), String.format(Locale.ROOT,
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
	public static final String TILE_MODEL_CHOICE = "Tile model choice (--tile-model auto)", MODEL_CHOICE =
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
			rows.add(Arrays.asList(names[k], NumberText.asTyped(p[0]), NumberText.asTyped(p[1]), f3(dx), f3(dy), f3(Math.hypot(dx, dy)), f3(Math.hypot(
				rx, ry))));
		}
		return rows;
	}

	private static List<String> sweepRow(final String what, final OffsetSweep.Row c) {
		return Arrays.asList(what, NumberText.asTyped(c.dx), NumberText.asTyped(c.dy), g(c.k), f3(c.xc), f3(c.yc), String.format(Locale.ROOT, "%.4f",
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
