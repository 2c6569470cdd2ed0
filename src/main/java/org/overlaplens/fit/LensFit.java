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
	/** Residual standard deviation per coordinate of a pairwise residual (px). */
	public final double residualSigma;
	public final ResidualStats before, after, heldout;
	public final int total, inliers;
	/** The paper objective's final mean D (eq. 3), NaN for reprojection. */
	public final double paperD;
	public final List<String> warnings;
	/** --model auto: every family tried; else just this one. */
	public final List<Candidate> candidates;

	/** One family's figures under --model auto. */
	public static final class Candidate {
		public final String type;
		public final int parameters;
		public final double heldoutRms, afterRms;
		public final int inliers;
		/** Null when usable, else why it was refused. */
		public final String refused;

		public Candidate(final String type, final int parameters, final double heldoutRms, final double afterRms,
			final int inliers, final String refused)
		{
			this.type = type;
			this.parameters = parameters;
			this.heldoutRms = heldoutRms;
			this.afterRms = afterRms;
			this.inliers = inliers;
			this.refused = refused;
		}
	}

	LensFit(final LensModel model, final String objective, final TilePlacement tileModel, final List<String> tiles,
		final String fixedTile, final Map<String, double[]> placements, final Map<String, double[]> offsets,
		final Map<String, double[]> offsetStandardErrors, final double[] modelValues,
		final double[] modelStandardErrors, final double[][] modelCorrelation, final double conditionNumber,
		final double residualSigma, final ResidualStats before, final ResidualStats after,
		final ResidualStats heldout, final int total, final int inliers, final double paperD,
		final List<String> warnings, final List<Candidate> candidates)
	{
		this.model = model;
		this.objective = objective;
		this.tileModel = tileModel;
		this.tiles = tiles;
		this.fixedTile = fixedTile;
		this.placements = placements;
		this.offsets = offsets;
		this.offsetStandardErrors = offsetStandardErrors;
		this.modelValues = modelValues;
		this.modelStandardErrors = modelStandardErrors;
		this.modelCorrelation = modelCorrelation;
		this.conditionNumber = conditionNumber;
		this.residualSigma = residualSigma;
		this.before = before;
		this.after = after;
		this.heldout = heldout;
		this.total = total;
		this.inliers = inliers;
		this.paperD = paperD;
		this.warnings = warnings;
		this.candidates = candidates;
	}

	LensFit withCandidates(final List<Candidate> c) {
		return new LensFit(model, objective, tileModel, tiles, fixedTile, placements, offsets, offsetStandardErrors,
			modelValues, modelStandardErrors, modelCorrelation, conditionNumber, residualSigma, before, after, heldout,
			total, inliers, paperD, warnings, c);
	}
}
