package org.overlaplens.fit;

import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.overlaplens.model.FieldError;
import org.overlaplens.model.LensModel;

/**
 * What {@code --model auto} and {@code --tile-model auto} tried and why they chose what they did
 * ({@link ModelSelection}): result.json's {@code model_choice}. No timings, nothing random.
 */
public final class ModelChoiceRecord {

	/** One candidate (a lens family, its polynomial degree, a tile placement) and its figures. */
	public static final class Entry {
		public final String model;
		/** The polynomial's degree; 0 for the other families. */
		public final int degree;
		public final String tileModel;
		/** Estimated parameters: the model's and the placements of every tile but the fixed ones. */
		public final int parameters;
		/** The spatial cross-validation's held-out rms (px) with its loss cap; NaN when refused. */
		public final double cvRmsPx;
		/** Rms over the tile of the correction's standard error, modulo affine (px), and of its size. */
		public final double uncertaintyRmsPx, correctionRmsPx;
		/** sqrt(CV mean square + 2 x uncertainty^2) (px), what the choice compares; NaN when not scored (its fit or a refit failed). */
		public final double tileScorePx;
		/** Whether its tile score is within one standard error of the best eligible candidate's. */
		public final boolean withinNoise;
		/** Null when eligible, else why not. */
		public final String refused;

		Entry(final String model, final int degree, final String tileModel, final int parameters, final double cvRmsPx,
			final double uncertaintyRmsPx, final double correctionRmsPx, final double tileScorePx, final boolean withinNoise,
			final String refused)
		{
			this.model = model;
			this.degree = degree;
			this.tileModel = tileModel;
			this.parameters = parameters;
			this.cvRmsPx = cvRmsPx;
			this.uncertaintyRmsPx = uncertaintyRmsPx;
			this.correctionRmsPx = correctionRmsPx;
			this.tileScorePx = tileScorePx;
			this.withinNoise = withinNoise;
			this.refused = refused;
		}

		/** The fit's residual sigma per coordinate (px); NaN when not fitted. */
		public double sigmaPx = Double.NaN;
		/** Rms and largest difference over the tile, modulo affine, of its correction from the chosen one (px). */
		public double differsRmsPx = Double.NaN, differsMaxPx = Double.NaN;
		/** Whether its spatial-CV score is within one standard error of the best one: it fits the overlaps as well. */
		public boolean fitsOverlapsEqually;

		/** The figures that compare it with the chosen candidate (issue 25 item 3). */
		void compare(final double sigma, final LensModel model, final LensModel chosen, final boolean equally) {
			sigmaPx = sigma;
			final FieldError d = FieldError.of(model, chosen, model.width, model.height, CorrectionUncertainty.GRID);
			differsRmsPx = d.rms;
			differsMaxPx = d.max;
			fitsOverlapsEqually = equally;
		}

		/** "division", "polynomial d=3" (as the reason and the report spell it). */
		public String label() {
			return degree > 0 ? model + " d=" + degree : model;
		}

		Map<String, Object> toJson(final boolean chosen) {
			final Map<String, Object> m = new LinkedHashMap<>();
			m.put("model", model);
			if (degree > 0) m.put("degree", degree);
			m.put("tile_model", tileModel);
			m.put("params", parameters);
			m.put("cv_rms_px", cvRmsPx);
			m.put("uncertainty_rms_px", uncertaintyRmsPx);
			m.put("correction_rms_px", correctionRmsPx);
			m.put("tile_score_px", tileScorePx);
			m.put("within_noise", withinNoise);
			if (!Double.isNaN(sigmaPx)) {
				m.put("sigma_px", sigmaPx);
				m.put("differs_from_chosen_rms_px", differsRmsPx);
				m.put("differs_from_chosen_max_px", differsMaxPx);
				m.put("fits_overlaps_equally", fitsOverlapsEqually);
			}
			m.put("chosen", chosen);
			if (refused != null) m.put("refused", refused);
			return m;
		}
	}

	/** One stage: the tile placement (under --tile-model auto), then the lens model. */
	public static final class Stage {
		public final List<Entry> candidates;
		/** Index of the chosen entry. */
		public final int chosen;
		/** The held-out loss cap (px): each held-out residual counts as min(rho, cap). */
		public final double capPx;
		public final String reason;

		Stage(final List<Entry> candidates, final int chosen, final double capPx, final String reason) {
			this.candidates = Collections.unmodifiableList(new ArrayList<>(candidates));
			this.chosen = chosen;
			this.capPx = capPx;
			this.reason = reason;
		}

		public Entry chosen() {
			return candidates.get(chosen);
		}

		/**
		 * Of the other eligible candidates (not refused) that fit the overlaps about equally, the one whose correction
		 * differs most from the chosen one over the tile (rms modulo affine); null when there is none. Its difference
		 * is a floor for the uncertainty of the chosen correction: the overlaps cannot tell the two apart. (A refused
		 * candidate is left out: its own correction is not determined by the data, so its difference says little
		 * about the chosen one.)
		 */
		public Entry widestEqual() {
			Entry w = null;
			for (int i = 0; i < candidates.size(); i++) {
				final Entry e = candidates.get(i);
				if (i != chosen && e.refused == null && e.fitsOverlapsEqually && (w == null || e.differsRmsPx > w
					.differsRmsPx))
					w = e;
			}
			return w;
		}

		/** The fitted candidate with the lowest residual sigma: the noise floor these matches allow; null if none. */
		public Entry closest() {
			Entry c = null;
			for (final Entry e : candidates) if (!Double.isNaN(e.sigmaPx) && (c == null || e.sigmaPx < c.sigmaPx)) c = e;
			return c;
		}

		List<Object> candidatesJson() {
			final List<Object> l = new ArrayList<>();
			for (int i = 0; i < candidates.size(); i++) l.add(candidates.get(i).toJson(i == chosen));
			return l;
		}
	}

	/** Blocks per side of the tile and the number of non-empty blocks (folds). */
	public final int blocks, folds;
	/** The placement's stage (null unless --tile-model auto) and the lens model's (null unless --model auto). */
	public final Stage placement, model;

	/**
	 * Matches the choice was made on and matches in all ({@link MatchSubsample}: a stratified subsample when there
	 * are many; the chosen candidate is then fitted on all); 0 when not recorded.
	 */
	public int matchesUsed, matchesTotal;
	/**
	 * What the choice ran on when that was a representative set of the tiles ({@link RepresentativeTiles}), for
	 * result.json's model_choice.tiles; null (no key) when it ran on all tiles.
	 */
	private final Map<String, Object> tiles;

	ModelChoiceRecord(final int blocks, final int folds, final Stage placement, final Stage model) {
		this(blocks, folds, placement, model, null);
	}

	ModelChoiceRecord(final int blocks, final int folds, final Stage placement, final Stage model,
		final Map<String, Object> tiles)
	{
		this.blocks = blocks;
		this.folds = folds;
		this.placement = placement;
		this.model = model;
		this.tiles = tiles;
	}

	/** The stage that made the final choice. */
	public Stage last() {
		return model != null ? model : placement;
	}

	/** result.json's {@code model_choice}. */
	public Map<String, Object> toJson() {
		final Map<String, Object> m = new LinkedHashMap<>();
		m.put("method", "spatial cross-validation: each fold holds out every match with either end in one block of " +
			"the tile, refits on the rest and scores the held-out residuals; the tile score adds twice the squared " +
			"uncertainty of the correction over the tile, which no fold sees; the fewest parameters within one " +
			"standard error of the best tile score wins; candidates whose correction is not well above its uncertainty " +
			"are refused");
		m.put("blocks", java.util.Arrays.<Object> asList(blocks, blocks));
		m.put("folds", folds);
		if (tiles != null) m.put("tiles", tiles);
		if (matchesTotal > 0 && matchesUsed < matchesTotal) {
			final Map<String, Object> sub = new LinkedHashMap<>();
			sub.put("matches", matchesUsed);
			sub.put("of", matchesTotal);
			sub.put("how", "each tile pair and each block of its first tile keeps its share (at least " + MatchSubsample
				.MIN_PER_STRATUM + " matches), the matches of lowest seeded hash; the chosen candidate is then fitted " +
				"on all matches, started from its optimum on the subsample");
			m.put("choice_subsample", sub);
		}
		if (placement != null) {
			m.put("tile_model_candidates", placement.candidatesJson());
			m.put("tile_model_loss_cap_px", placement.capPx);
			m.put("tile_model_reason", placement.reason);
		}
		if (model != null) {
			m.put("candidates", model.candidatesJson());
			m.put("loss_cap_px", model.capPx);
		}
		final Entry c = last().chosen();
		final Map<String, Object> ch = new LinkedHashMap<>();
		ch.put("model", c.model);
		if (c.degree > 0) ch.put("degree", c.degree);
		ch.put("tile_model", c.tileModel);
		m.put("chosen", ch);
		m.put("reason", last().reason);
		final Entry w = last().widestEqual();
		if (w != null) {
			final Map<String, Object> sp = new LinkedHashMap<>();
			sp.put("against", w.label() + " with " + w.tileModel + " tiles");
			sp.put("rms_px", w.differsRmsPx);
			sp.put("max_px", w.differsMaxPx);
			m.put("choice_spread", sp);
		}
		return m;
	}
}
