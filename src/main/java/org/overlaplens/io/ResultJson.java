package org.overlaplens.io;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.overlaplens.fit.CorrectionUncertainty;
import org.overlaplens.fit.LensFit;
import org.overlaplens.fit.PriorVerdict;
import org.overlaplens.model.LensModel;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.util.Json;
import org.overlaplens.util.Software;

/**
 * result.json of docs/cli.md from a {@link LensFit}: the required keys exactly as specified
 * (model with type, parameters, center, tile_size, standard_error; offsets; residual_px before / after /
 * heldout_after; matches; nonlinear_transform), plus correlation, condition number, placements,
 * the correction's uncertainty over the tile, candidates, warnings and the {@link org.overlaplens.fit.Verdict}. No timings (results must be reproducible byte for byte).
 */
public final class ResultJson {

	private ResultJson() {}

	public static Map<String, Object> build(final LensFit fit, final Map<String, Object> nonlinearTransformOrNull) {
		final Map<String, Object> root = new LinkedHashMap<>();
		final LensModel model = fit.model;
		final Map<String, Object> m = model.toJson();
		m.put("standard_error", standardErrors(model, fit.modelStandardErrors));
		final Map<String, Object> corr = new LinkedHashMap<>();
		corr.put("parameters", Arrays.asList(model.reportNames()));
		final List<Object> rows = new ArrayList<>();
		for (final double[] r : fit.modelCorrelation) rows.add(list(r));
		corr.put("matrix", rows);
		m.put("correlation", corr);
		m.put("condition_number", fit.conditionNumber);
		if (fit.bendingJson() != null) m.put("bending_energy", fit.bendingJson());
		root.put("model", m);
		final Map<String, Object> offsets = new LinkedHashMap<>(), offSe = new LinkedHashMap<>();
		for (final String id : fit.tiles) {
			offsets.put(id, list(fit.offsets.get(id)));
			offSe.put(id, list(fit.offsetStandardErrors.get(id)));
		}
		root.put("offsets", offsets);
		root.put("offsets_standard_error", offSe);
		root.put("fixed_tile", fit.fixedTile);
		root.put("objective", fit.objective);
		final Map<String, Object> tm = new LinkedHashMap<>();
		tm.put("type", fit.tileModel.label());
		tm.put("form", "g = A (u - m) + m + t, m = tile middle; parameters tx, ty, then A - I in px at radius w/2");
		final Map<String, Object> pl = new LinkedHashMap<>();
		for (final String id : fit.tiles) pl.put(id, list(fit.placements.get(id)));
		tm.put("parameters", pl);
		root.put("tile_model", tm);
		final Map<String, Object> res = new LinkedHashMap<>();
		res.put("before", fit.before.toJson());
		res.put("after", fit.after.toJson());
		if (fit.heldout != null) res.put("heldout_after", fit.heldout.toJson());
		res.put("sigma_per_coordinate", fit.residualSigma);
		res.put("definition", "per match sqrt((|e_ab|^2 + |e_ba|^2) / 2), e = raw-pixel reprojection error, inliers");
		root.put("residual_px", res);
		final CorrectionUncertainty cu = fit.correctionUncertainty;
		final Map<String, Object> unc = new LinkedHashMap<>();
		unc.put("rms", cu.rms);
		unc.put("max", cu.max);
		unc.put("grid", Arrays.<Object> asList(cu.nx, cu.ny));
		unc.put("definition", "standard error of the correction's 2-D displacement on the grid over the whole tile, " +
			"modulo an affine; from the parameter covariance, linearised" + (cu.includesBias ? "; with the bending " +
				"penalty's estimated bias: sqrt(standard error^2 + bias^2) per grid point" : ""));
		if (cu.includesBias) {
			unc.put("standard_error_rms", cu.seRms);
			unc.put("standard_error_max", cu.seMax);
			unc.put("penalty_bias_rms", cu.biasRms);
			unc.put("penalty_bias_max", cu.biasMax);
		}
		root.put("correction_uncertainty_px", unc);
		if (!Double.isNaN(fit.meanDistance)) root.put("paper_mean_D_px", fit.meanDistance);
		final Map<String, Object> matches = new LinkedHashMap<>();
		matches.put("total", fit.total);
		matches.put("inliers", fit.inliers);
		root.put("matches", matches);
		if (fit.candidates.size() > 1) {
			final List<Object> c = new ArrayList<>();
			for (final LensFit.Candidate k : fit.candidates) {
				final Map<String, Object> e = new LinkedHashMap<>();
				e.put("type", k.type);
				if (k.degree > 0) e.put("degree", k.degree);
				e.put("parameters", k.parameters);
				e.put("heldout_rms_px", k.heldoutRms);
				e.put("after_rms_px", k.afterRms);
				e.put("inliers", k.inliers);
				e.put("chosen", k.chosen);
				if (k.refused != null) e.put("refused", k.refused);
				c.add(e);
			}
			root.put("candidates", c);
		}
		putModelChoice(root, fit);
		root.put("warnings", new ArrayList<Object>(fit.warnings));
		if (fit.prior() != null) root.put("prior", fit.prior().toJson());
		root.put("verdict", PriorVerdict.json(fit));
		if (nonlinearTransformOrNull != null) root.put("nonlinear_transform", nonlinearTransformOrNull);
		addSoftware(root);
		return root;
	}

	/** "software": {name, version, commit} of the build that wrote the file (util.Software). */
	static void addSoftware(final Map<String, Object> root) {
		root.put("software", Software.running().toJson());
	}

	/** model_choice: what --model auto / --tile-model auto tried and why ({@link ModelChoiceRecord}). */
	static void putModelChoice(final Map<String, Object> root, final LensFit fit) {
		if (fit.modelChoice != null) root.put("model_choice", fit.modelChoice.toJson());
	}

	/** division: {"K", "center": [x, y]}; division2: {"K1", "K2", "center"}; others: one entry per name. */
	static Map<String, Object> standardErrors(final LensModel model, final double[] se) {
		final Map<String, Object> m = new LinkedHashMap<>();
		final String[] names = model.reportNames();
		if (model instanceof RadialDivisionModel) {
			final int t = ((RadialDivisionModel) model).terms();
			for (int i = 0; i < t; i++) m.put(names[i], se[i]);
			m.put("center", Arrays.asList(se[t], se[t + 1]));
			return m;
		}
		for (int i = 0; i < names.length; i++) m.put(names[i], se[i]);
		return m;
	}

	private static List<Object> list(final double[] v) {
		return Json.list(v);
	}
}
