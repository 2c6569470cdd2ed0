package org.overlaplens.pipeline;

import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.SplittableRandom;

import org.overlaplens.OverlapLensException;
import org.overlaplens.fit.FitOptions;
import org.overlaplens.fit.LensEstimator;
import org.overlaplens.fit.LensFit;
import org.overlaplens.fit.PriorVerdict;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.FieldError;
import org.overlaplens.model.LensModel;
import org.overlaplens.model.LensPrior;
import org.overlaplens.model.RadialDivisionModel;

/**
 * {@code plan} (issue 30 item 4): which acquisition pins the lens. For each montage of {@link #CHOICES} it synthesises
 * the matches such a montage would give - uniform in every pairwise overlap at {@link Options#density} per Mpx^2,
 * each point mapped into both tiles through the lens (the inverse of the correction), plus the SIFT noise of the
 * verdict (0.3 px per coordinate) - fits them as estimate would (the same options, --prior included) and reports what
 * the verdict reads: the correction's uncertainty over the whole tile modulo an affine ({@code
 * correction_uncertainty_px}), the decision, and the actual error of the fitted correction against the lens it was
 * synthesised from (the synthesis knows it). Seeded: the same input gives the same table.
 */
public final class AcquisitionPlan {

	/** The acquisitions compared: columns, rows, overlap fraction. */
	public static final double[][] CHOICES = { { 2, 2, 0.1 }, { 2, 2, 0.2 }, { 3, 3, 0.1 }, { 3, 3, 0.2 }, { 3, 3, 0.3 },
		{ 3, 3, 0.5 }, { 4, 4, 0.2 } };
	/** SIFT localisation noise per coordinate (the verdict's, fit/Verdict). */
	public static final double NOISE_PX = 0.3;

	public static final class Options {
		public int width = 2048, height = 2048;
		/** The lens: a calibration (--lens), else the prior's correction ({@code fit.prior}, also fitted against), else a division K. */
		public LensPrior lens;
		/** Division model K (px^-2) when there is no prior; NaN: synth's default for the tile width. */
		public double k = Double.NaN;
		/** Matches per Mpx^2 of overlap (synth's texture gives ~1300 at 640x540 px tiles). */
		public double density = 1300;
		public FitOptions fit = new FitOptions();
		public long seed = 1;

		/** Refuses what no plan may take, in one line naming the option, before any work. */
		public void validate() {
			PlanOptionSpecs.SET.check(this);
			fit.validate();
			if (!Double.isNaN(k) && (lens != null || fit.prior != null)) throw OverlapLensException.badOption("--k and " +
				(lens != null ? "--lens" : "--prior") + " exclude each other (the calibration is the lens)");
		}
	}

	/** One acquisition's prediction. */
	public static final class Row {
		public final String acquisition;
		public final int matches;
		public final String model, decision, failure;
		public final double uncertaintyRms, uncertaintyMax, errorRms;
		/**
		 * Under auto: the largest whole-tile difference (max, px) of a candidate that fits the overlaps as well, which
		 * the verdict takes as a floor of the uncertainty (fit/Verdict); NaN otherwise.
		 */
		public double choiceSpreadMax = Double.NaN;

		Row(final String acquisition, final int matches, final String model, final String decision, final double ur,
			final double um, final double er, final String failure)
		{
			this.acquisition = acquisition;
			this.matches = matches;
			this.model = model;
			this.decision = decision;
			this.uncertaintyRms = ur;
			this.uncertaintyMax = um;
			this.errorRms = er;
			this.failure = failure;
		}

		@Override
		public String toString() {
			if (failure != null) return String.format(Locale.ROOT, "%-12s %7d  %s", acquisition, matches, failure);
			return String.format(Locale.ROOT, "%-12s %7d  %-26s %8.3f %8.3f %8s %8.3f  %s", acquisition, matches, model,
				uncertaintyRms, uncertaintyMax, Double.isNaN(choiceSpreadMax) ? "-" : String.format(Locale.ROOT, "%.3f",
					choiceSpreadMax), errorRms, decision);
		}
	}

	public static final String HEADER = String.format(Locale.ROOT, "%-12s %7s  %-26s %8s %8s %8s %8s  %s", "acquisition",
		"matches", "model", "unc_rms", "unc_max", "choice", "err_rms", "verdict");

	private AcquisitionPlan() {}

	/**
	 * The rows, one per geometry of {@link #CHOICES}; each finished geometry is a step of {@code progress}, whose
	 * stop request ends the run between and inside the fits.
	 */
	public static List<Row> run(final Options o, final Progress progress) {
		o.validate();
		return org.overlaplens.util.Cancellation.during(progress::cancelled, () -> rows(o, progress));
	}

	private static List<Row> rows(final Options o, final Progress progress) {
		if (o.width < 32 || o.height < 32) throw OverlapLensException.badOption("--tile-size must be 32 px or more");
		final LensPrior given = o.lens != null ? o.lens : o.fit.prior;
		final LensModel lens = given != null ? given.onTile(o.width, o.height).polynomial : RadialDivisionModel
			.exact(o.width, o.height, Double.isNaN(o.k) ? SynthPipeline.defaultK(o.width) : o.k, 0.5 * o.width, 0.5 *
				o.height);
		final List<Row> rows = new ArrayList<>();
		for (final double[] c : CHOICES) {
			final Row r = one(lens, (int) c[0], (int) c[1], c[2], o);
			rows.add(r);
			progress.step("plan", rows.size(), CHOICES.length, r.acquisition);
		}
		return Collections.unmodifiableList(rows);
	}

	static Row one(final LensModel lens, final int cols, final int rows, final double overlap, final Options o) {
		final String label = String.format(Locale.ROOT, "%dx%d @ %.0f%%", cols, rows, 100 * overlap);
		final Map<String, double[]> offsets = new LinkedHashMap<>();
		final Map<String, int[]> sizes = new LinkedHashMap<>();
		for (int r = 0; r < rows; r++) for (int c = 0; c < cols; c++) {
			final String id = "r" + r + "c" + c;
			offsets.put(id, new double[] { c * o.width * (1 - overlap), r * o.height * (1 - overlap) });
			sizes.put(id, new int[] { o.width, o.height });
		}
		final List<PointMatch> m = matches(lens, offsets, o.width, o.height, o.density, o.seed);
		try {
			final FitOptions f = o.fit.copy();
			f.folds = 0;
			final LensFit fit = LensEstimator.estimate(m, sizes, offsets, "r0c0", f);
			final String d = String.valueOf(PriorVerdict.json(fit).get("decision"));
			final double err = FieldError.of(fit.model, lens, o.width, o.height).rms;
			final String model = fit.model.type() + (fit.model instanceof org.overlaplens.model.PolynomialModel ? " d=" +
				((org.overlaplens.model.PolynomialModel) fit.model).degree() : "") + ", " + fit.tileModel.label();
			final Row row = new Row(label, m.size(), model, d, fit.correctionUncertainty.rms, fit.correctionUncertainty.max,
				err, null);
			final org.overlaplens.fit.ModelChoiceRecord.Entry other = fit.modelChoice == null ? null : fit.modelChoice
				.last().widestEqual();
			if (other != null) row.choiceSpreadMax = other.differsMaxPx;
			return row;
		}
		catch (final OverlapLensException e) {
			// a stop request ends the whole plan, not this geometry's row
			if (e.kind() == OverlapLensException.Kind.CANCELLED) throw e;
			return new Row(label, m.size(), null, null, Double.NaN, Double.NaN, Double.NaN, "no fit: " + e.getMessage());
		}
	}

	/** Uniform points of every pairwise overlap, into both tiles through the lens's inverse, with the SIFT noise. */
	static List<PointMatch> matches(final LensModel lens, final Map<String, double[]> offsets, final int w, final int h,
		final double density, final long seed)
	{
		final SplittableRandom rnd = new SplittableRandom(seed);
		final List<String> ids = new ArrayList<>(offsets.keySet());
		final List<PointMatch> out = new ArrayList<>();
		final double[] pa = new double[2], pb = new double[2];
		for (int a = 0; a < ids.size(); a++) for (int b = a + 1; b < ids.size(); b++) {
			final double[] oa = offsets.get(ids.get(a)), ob = offsets.get(ids.get(b));
			final double x0 = Math.max(oa[0], ob[0]), x1 = Math.min(oa[0], ob[0]) + w;
			final double y0 = Math.max(oa[1], ob[1]), y1 = Math.min(oa[1], ob[1]) + h;
			if (x1 <= x0 || y1 <= y0) continue;
			final long n = Math.round(density * (x1 - x0) * (y1 - y0) / 1e6);
			for (long k = 0; k < n; k++) {
				final double gx = x0 + (x1 - x0) * rnd.nextDouble(), gy = y0 + (y1 - y0) * rnd.nextDouble();
				lens.inverse(gx - oa[0], gy - oa[1], pa);
				lens.inverse(gx - ob[0], gy - ob[1], pb);
				if (!inside(pa, w, h) || !inside(pb, w, h)) continue;
				out.add(new PointMatch(ids.get(a), pa[0] + NOISE_PX * gauss(rnd), pa[1] + NOISE_PX * gauss(rnd), ids.get(b),
					pb[0] + NOISE_PX * gauss(rnd), pb[1] + NOISE_PX * gauss(rnd)));
			}
		}
		return out;
	}

	private static boolean inside(final double[] p, final int w, final int h) {
		return p[0] >= 0 && p[1] >= 0 && p[0] < w && p[1] < h;
	}

	private static double gauss(final SplittableRandom rnd) {
		final double u = 1 - rnd.nextDouble(), v = rnd.nextDouble();
		return Math.sqrt(-2 * Math.log(u)) * Math.cos(2 * Math.PI * v);
	}
}
