package org.overlaplens.report;

import java.awt.image.BufferedImage;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.overlaplens.analysis.PatchStatistics;
import org.overlaplens.fit.CorrectionUncertainty;
import org.overlaplens.fit.LensFit;
import org.overlaplens.fit.Regularizer;
import org.overlaplens.model.FieldError;
import org.overlaplens.model.LensModel;
import org.overlaplens.match.PointMatch;
import org.overlaplens.plot.FieldMapFigure;
import org.overlaplens.plot.PatchStatsFigure;
import org.overlaplens.plot.Png;
import org.overlaplens.plot.QuiverPlot;
import org.overlaplens.plot.ScatterPlot;
import org.overlaplens.plot.SweepFigure;
import org.overlaplens.util.NumberText;

/**
 * The figures of an estimate run, by file name: the method's Figure 1, residual vectors before and after (one
 * magnification), residual against radius, the correction's size modulo an affine and its standard error over
 * the tile, the correction field and, when swept, the method's heatmaps (Figures 2-5).
 * Residuals here are the montage-frame disagreement of a match, g_B(c(x_b)) - g_A(c(x_a)), drawn at x_a in
 * tile A's pixels (before: no correction, the pre-estimated offsets).
 */
public final class EstimateFigures {

	/** File name -> image, in report order. */
	public final Map<String, BufferedImage> images = new LinkedHashMap<>();
	/** File name -> caption. */
	final Map<String, String> captions = new LinkedHashMap<>();
	/** Per match (matches' order): its montage disagreement before and after the correction (px). */
	double[] before, after;
	/** The matches those are of. */
	List<PointMatch> matches;

	/**
	 * @param matches the fit's matches, in their order
	 * @param initial tile id -> its offset before the fit (the pre-estimated one)
	 */
	public static EstimateFigures make(final EstimateRun run, final List<PointMatch> matches,
		final Map<String, double[]> initial)
	{
		final LensFit fit = run.fit;
		final EstimateRun.Analyses analyses = run.analyses;
		final EstimateRun.Sweep sweep = run.sweep;
		final EstimateRun.Settings o = run.settings;
		final EstimateFigures f = new EstimateFigures();
		final LensModel model = fit.model;
		final int w = model.width, h = model.height;
		if (analyses.patches != null) f.add("figure1_patch_stats.png", PatchStatsFigure.render(analyses.patches, String
			.format(Locale.ROOT, "4-way overlap %.0f x %.0f px in 4 x 4 patches, w = %s px, t = %s", analyses.region.rect(
				0).width(), analyses.region.rect(0).height(), NumberText.asTyped(o.analysisWindow), NumberText.asTyped(
					o.norm)), pairTitles(analyses, run.tileNames)), "The method's Figure 1: mean dx, dy per patch and pair; bars: standard deviations");

		final int n = matches.size();
		final double[] x = new double[n], y = new double[n], u0 = new double[n], v0 = new double[n], u1 = new double[n],
			v1 = new double[n], r = new double[n], e0 = new double[n], e1 = new double[n];
		final double[] ca = new double[2], cb = new double[2], ga = new double[2], gb = new double[2];
		final double[] centre = centre(fit);
		for (int i = 0; i < n; i++) {
			final PointMatch m = matches.get(i);
			x[i] = m.xa;
			y[i] = m.ya;
			final double[] oa = initial.get(m.tileA), ob = initial.get(m.tileB);
			u0[i] = m.xb + ob[0] - m.xa - oa[0];
			v0[i] = m.yb + ob[1] - m.ya - oa[1];
			model.apply(m.xa, m.ya, ca);
			model.apply(m.xb, m.yb, cb);
			place(fit, m.tileA, ca, ga);
			place(fit, m.tileB, cb, gb);
			u1[i] = gb[0] - ga[0];
			v1[i] = gb[1] - ga[1];
			r[i] = Math.hypot(m.xa - centre[0], m.ya - centre[1]);
			e0[i] = Math.hypot(u0[i], v0[i]);
			e1[i] = Math.hypot(u1[i], v1[i]);
		}
		f.matches = matches;
		f.before = e0;
		f.after = e1;
		// one magnification and colour scale for both: "after" must look as small as it is
		final QuiverPlot qb = new QuiverPlot("Residual vectors before correction (offsets only)", w, h, x, y, u0, v0),
			qa = new QuiverPlot("Residual vectors after correction (" + model.type() + ")", w, h, x, y, u1, v1);
		final double common = Math.max(qb.typical(), qa.typical());
		f.add("residuals_before.png", qb.scale(common).render(760, 570 * h / w + 110), "Disagreement of each match in " +
			"the montage before correction, averaged on a grid and drawn at its position in the fixed tile of the pair; " +
			"coloured by length");
		f.add("residuals_after.png", qa.scale(common).render(760, 570 * h / w + 110), "The same after the fitted " +
			"correction and tile placements, on the same magnification and colour scale as before");
		f.add("residual_vs_radius.png", ScatterPlot.residualVsRadius("Residual against radius").add("before", r, e0).add(
			"after", r, e1).quantiles(12).render(760, 460), "Residual length against the distance from the distortion " +
				"centre (" + String.format(Locale.ROOT, "%.0f, %.0f", centre[0], centre[1]) + "), with the median and " +
				"95th percentile per radius bin");

		final int g = CorrectionUncertainty.GRID;
		final double[][] pts = FieldError.grid(w, h, g);
		// the verdict's size: the displacement after its own least-squares affine (the placements absorb that)
		final double[][] affine = FieldError.displacementAffine(model, w, h, g);
		final double[] c = new double[2];
		final double[] du = new double[pts.length], dv = new double[pts.length], size = new double[pts.length];
		for (int k = 0; k < pts.length; k++) {
			model.apply(pts[k][0], pts[k][1], c);
			du[k] = c[0] - pts[k][0] - FieldError.evaluate(affine[0], pts[k]);
			dv[k] = c[1] - pts[k][1] - FieldError.evaluate(affine[1], pts[k]);
			size[k] = Math.hypot(du[k], dv[k]);
		}
		f.add("correction_magnitude.png", new FieldMapFigure("Size of the correction modulo an affine (px)", "px", w, h,
			g, size).distortedGrid(du, dv).render(760, 560 * h / w + 120), "How far the correction moves each pixel of the " +
				"tile once an affine is removed (the placements absorb that part; result.json verdict's " +
				"correction_max_px is the largest), with contours and the tile's grid drawn through it, magnified");
		f.add("correction_uncertainty.png", new FieldMapFigure("Standard error of the correction modulo an affine (px)",
			"px", w, h, g, fit.correctionUncertainty.perPoint()).render(760, 560 * h / w + 120), "The correction's " +
				"standard error over the tile (from the fit's covariance, linearised; result.json " +
				"correction_uncertainty_px): where the overlaps do not reach, it grows");

		final int gq = 25;
		final double[] gx = new double[gq * gq], gy = new double[gq * gq], gu = new double[gq * gq], gv = new double[gq *
			gq];
		for (int j = 0, k = 0; j < gq; j++) for (int i = 0; i < gq; i++, k++) {
			gx[k] = (w - 1) * i / (gq - 1.0);
			gy[k] = (h - 1) * j / (gq - 1.0);
			model.apply(gx[k], gy[k], c);
			gu[k] = c[0] - gx[k];
			gv[k] = c[1] - gy[k];
		}
		f.add("correction_field.png", new QuiverPlot("Correction field over the tile (corrected - raw)", w, h, gx, gy,
			gu, gv).cells(0).render(760, 570 * h / w + 110), "How far the correction moves each raw pixel of the tile, " +
				"affine part included (what TrakEM2 applies)");

		if (sweep != null) f.add("sweep.png", SweepFigure.draw("Offset sweep of tile " + sweep.movedTile +
			", regularizer " + o.regularizer + (o.regularizer == Regularizer.NONE ? "" :
				", lambda " + NumberText.asTyped(o.lambda)), sweep.rows, sweep.dxs, sweep.dys, w, h), "The method's " +
					"Figures 2-5: K (px^-2), xc, yc and the final D per shift (dx, dy) of the second tile's origin; the best " +
					"cell is marked, cells that ran off (centre more than a tile outside, or K of no size) are grey");
		return f;
	}

	/** Figure 1's panel titles: each pair label ("T0T1", indices into the chosen tiles) as the two tiles' names. */
	static Map<String, String> pairTitles(final EstimateRun.Analyses analyses, final List<String> tileNames) {
		final Map<String, String> t = new LinkedHashMap<>();
		for (final PatchStatistics.Patch p : analyses.patches)
			t.computeIfAbsent(p.pair, k -> EstimateReport.pairName(k, tileNames).replace(" - ", " and "));
		return t;
	}

	private void add(final String file, final BufferedImage image, final String caption) {
		images.put(file, image);
		captions.put(file, caption);
	}

	/** File name -> PNG bytes, encoded once for the file and the report. */
	private final Map<String, byte[]> encoded = new LinkedHashMap<>();

	/** The figure {@code file} as PNG bytes (what the output folder writes, and the page embeds). */
	public byte[] png(final String file) {
		return encoded.computeIfAbsent(file, f -> Png.encode(images.get(f)));
	}

	/** The distortion centre where the model has one, else the tile middle. */
	public static double[] centre(final LensFit fit) {
		final String[] names = fit.model.reportNames();
		double xc = fit.model.width / 2.0, yc = fit.model.height / 2.0;
		for (int i = 0; i < names.length; i++) {
			if (names[i].equals("xc")) xc = fit.modelValues[i];
			if (names[i].equals("yc")) yc = fit.modelValues[i];
		}
		return new double[] { xc, yc };
	}

	private static void place(final LensFit fit, final String tile, final double[] u, final double[] out) {
		fit.tileModel.apply(fit.placements.get(tile), 0, fit.model.width / 2.0, fit.model.height / 2.0, fit.model.width /
			2.0, u[0], u[1], out);
	}
}
