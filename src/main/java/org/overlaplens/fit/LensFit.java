package org.overlaplens.fit;

import java.util.List;
import java.util.Map;

import org.overlaplens.model.LensModel;
import org.overlaplens.model.TilePlacement;

/** What {@link LensEstimator#estimate} found: the model, tile placements, residuals, uncertainty. */
public final class LensFit {

	public final LensModel model;
	public final String objective;
	public final TilePlacement tileModel;
	/** Tile ids, the fixed one first. */
	public final List<String> tiles;
	public final String fixedTile;
	/** Per tile: the placement parameters (tx, ty, then the linear part in px units). */
	public final Map<String, double[]> placements;
	/** Per tile: the montage position of the tile's pixel (0, 0) (the report's offset). */
	public final Map<String, double[]> offsets;
	/** Standard errors of the offsets (tx, ty); zero for the fixed tile. */
	public final Map<String, double[]> offsetStandardErrors;
	/** Model parameters in report units ({@link LensModel#reportNames()}) and their standard errors. */
	public final double[] modelValues, modelStandardErrors;
	/** Correlation matrix of the model parameters. */
	public final double[][] modelCorrelation;
	/** Condition number of the column-normalised Jacobian (all estimated parameters). */
	public final double conditionNumber;
	/** Standard error of the correction's displacement over the whole tile, modulo an affine. */
	public final CorrectionUncertainty correctionUncertainty;
	/** Residual standard deviation per coordinate of a pairwise residual (px). */
	public final double residualSigma;
	public final ResidualStats before, after, heldout;
	public final int total, inliers;
	/** The mean-distance objective's final mean D (eq. 3) in px, NaN for reprojection. */
	public final double meanDistance;
	public final List<String> warnings;
	/** --model auto: every candidate tried; else just this one. */
	public final List<Candidate> candidates;
	/** The smooth field's bending-energy penalty (--model smooth); null otherwise. */
	BendingPenalty bending;
	/** --prior: what the fit found against the prior ({@link PriorFit}); null otherwise. */
	PriorFit.Record prior;

	/** result.json's model "bending_energy" (--model smooth), or null for the other models. */
	public java.util.Map<String, Object> bendingJson() {
		return bending == null ? null : bending.toJson();
	}

	/** --prior's record (result.json "prior"), or null without a prior. */
	public PriorFit.Record prior() {
		return prior;
	}
	/** Each match's residual and inlier flag after the fit (set by LensEstimator once the fit is chosen). */
	MatchResiduals matchResiduals;

	/** Each match's residual after the fit and whether it was an inlier (matches.csv). */
	public MatchResiduals matchResiduals() {
		return matchResiduals;
	}
	/** What --model auto / --tile-model auto tried and why it chose this fit; null otherwise. */
	public final ModelChoiceRecord modelChoice;

	/** One candidate's figures under --model auto. */
	public static final class Candidate {
		public final String type;
		/** The polynomial's degree; 0 for the other families. */
		public final int degree;
		public final int parameters;
		/** Under --model auto the spatial cross-validation's held-out rms ({@link ModelSelection}). */
		public final double heldoutRms, afterRms;
		public final int inliers;
		/** Null when usable, else why it was refused. */
		public final String refused;
		/** Whether this candidate is the fit. */
		public final boolean chosen;

		/** The fit's only candidate. */
		public Candidate(final String type, final int parameters, final double heldoutRms, final double afterRms,
			final int inliers, final String refused)
		{
			this(type, 0, parameters, heldoutRms, afterRms, inliers, refused, true);
		}

		public Candidate(final String type, final int degree, final int parameters, final double heldoutRms,
			final double afterRms, final int inliers, final String refused, final boolean chosen)
		{
			this.type = type;
			this.degree = degree;
			this.parameters = parameters;
			this.heldoutRms = heldoutRms;
			this.afterRms = afterRms;
			this.inliers = inliers;
			this.refused = refused;
			this.chosen = chosen;
		}
	}

	/** The model and its uncertainty (report units). */
	static final class ModelEstimate {
		final LensModel model;
		final double[] values, standardErrors;
		final double[][] correlation;
		final double conditionNumber;
		final CorrectionUncertainty correctionUncertainty;

		ModelEstimate(final LensModel model, final double[] values, final double[] standardErrors,
			final double[][] correlation, final double conditionNumber, final CorrectionUncertainty correctionUncertainty)
		{
			this.model = model;
			this.values = values;
			this.standardErrors = standardErrors;
			this.correlation = correlation;
			this.conditionNumber = conditionNumber;
			this.correctionUncertainty = correctionUncertainty;
		}
	}

	/** Where the tiles went: per tile id, placement parameters, offset and its standard error. */
	static final class TileEstimate {
		final TilePlacement tileModel;
		final List<String> tiles;
		final String fixedTile;
		final Map<String, double[]> placements, offsets, offsetStandardErrors;

		TileEstimate(final TilePlacement tileModel, final List<String> tiles, final String fixedTile,
			final Map<String, double[]> placements, final Map<String, double[]> offsets,
			final Map<String, double[]> offsetStandardErrors)
		{
			this.tileModel = tileModel;
			this.tiles = tiles;
			this.fixedTile = fixedTile;
			this.placements = placements;
			this.offsets = offsets;
			this.offsetStandardErrors = offsetStandardErrors;
		}
	}

	/** Residual figures: noise per coordinate, before / after / held out, match counts. */
	static final class Residuals {
		final double sigma;
		final ResidualStats before, after, heldout;
		final int total, inliers;

		Residuals(final double sigma, final ResidualStats before, final ResidualStats after,
			final ResidualStats heldout, final int total, final int inliers)
		{
			this.sigma = sigma;
			this.before = before;
			this.after = after;
			this.heldout = heldout;
			this.total = total;
			this.inliers = inliers;
		}
	}

	LensFit(final ModelEstimate m, final TileEstimate t, final Residuals r, final String objective,
		final double meanDistance, final List<String> warnings, final List<Candidate> candidates)
	{
		this(m, t, r, objective, meanDistance, warnings, candidates, null);
	}

	private LensFit(final ModelEstimate m, final TileEstimate t, final Residuals r, final String objective,
		final double meanDistance, final List<String> warnings, final List<Candidate> candidates,
		final ModelChoiceRecord modelChoice)
	{
		this.model = m.model;
		this.modelValues = m.values;
		this.modelStandardErrors = m.standardErrors;
		this.modelCorrelation = m.correlation;
		this.conditionNumber = m.conditionNumber;
		this.correctionUncertainty = m.correctionUncertainty;
		this.tileModel = t.tileModel;
		this.tiles = t.tiles;
		this.fixedTile = t.fixedTile;
		this.placements = t.placements;
		this.offsets = t.offsets;
		this.offsetStandardErrors = t.offsetStandardErrors;
		this.residualSigma = r.sigma;
		this.before = r.before;
		this.after = r.after;
		this.heldout = r.heldout;
		this.total = r.total;
		this.inliers = r.inliers;
		this.objective = objective;
		this.meanDistance = meanDistance;
		this.warnings = warnings;
		this.candidates = candidates;
		this.modelChoice = modelChoice;
	}

	/** This fit with another list of candidates and the record of its choice (--model / --tile-model auto). */
	LensFit withChoice(final List<Candidate> c, final ModelChoiceRecord record) {
		final LensFit f = new LensFit(new ModelEstimate(model, modelValues, modelStandardErrors, modelCorrelation,
			conditionNumber, correctionUncertainty), new TileEstimate(tileModel, tiles, fixedTile, placements, offsets, offsetStandardErrors),
			new Residuals(residualSigma, before, after, heldout, total, inliers), objective, meanDistance, warnings, c,
			record);
		f.matchResiduals = matchResiduals;
		f.bending = bending;
		f.prior = prior;
		return f;
	}
}
