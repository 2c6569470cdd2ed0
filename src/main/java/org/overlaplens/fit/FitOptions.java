package org.overlaplens.fit;

import org.overlaplens.OverlapLensException;
import org.overlaplens.model.TilePlacement;

/**
 * Options of {@link LensEstimator}: public fields whose initial values are the defaults of {@code estimate},
 * {@code fit}, the Fiji command and the Spark job (all of them read them from here). The defaults are the path
 * that measured best over the whole tile on real lens fields (issue 25): {@code --model auto --tile-model auto};
 * the method's own path, {@code --model division --tile-model translation}, is {@link #reportMethod()}.
 */
public final class FitOptions implements Cloneable {

	/** One family, or auto (chosen by spatial cross-validation, {@link ModelSelection}; the default). */
	public ModelChoice model = ModelChoice.AUTO;
	/** reprojection (default) or paper (the report's D, eq. 3-6, Nelder-Mead, offsets fixed). */
	public Objective objective = Objective.REPROJECTION;
	/** eq. 4-6; the paper objective and the offset sweep only. */
	public Regularizer regularizer = Regularizer.NONE;
	public double lambda = 1;
	/** The placement when {@link #tileModelAuto} is false (and the reference one while it is chosen). */
	public TilePlacement tileModel = TilePlacement.TRANSLATION;
	/** {@code --tile-model auto} (the default): the placement is chosen as the model is ({@link ModelSelection}). */
	public boolean tileModelAuto = true;
	/**
	 * --model smooth: the bending-energy weight relative to the data ({@link BendingPenalty}); NaN: chosen by
	 * spatial cross-validation.
	 */
	public double bendingLambda = Double.NaN;
	/** Polynomial degree (of the polynomial family and of the NonLinearTransform written to TrakEM2). */
	public int degree = 5;
	/** k of the k-fold held-out residual; 0 or 1 skips it (the command line asks for 2..{@link #MAX_FOLDS}). */
	public int folds = 5;
	public long seed = 1;
	/** Outlier rejection threshold in robust sigmas (MAD-based). */
	public double rejectSigma = 4;
	/** Huber threshold in robust sigmas. */
	public double huberSigma = 2;
	public int maxRobustRounds = 8;
	/**
	 * --prior FILE: an earlier calibration the fit updates ({@link PriorFit}); null: none. Read by the pipeline
	 * (pipeline.PriorFile), mapped onto the tiles by the fit.
	 */
	public org.overlaplens.model.LensPrior prior;
	/** Threads for the estimator's passes over the matches; the result does not depend on it. */
	public int threads = 1;

	/**
	 * The method report's own path: its one-parameter division model (eq. 1) with translated tiles, as
	 * {@code --model division --tile-model translation} gives it; every other option at its default.
	 */
	public static FitOptions reportMethod() {
		final FitOptions o = new FitOptions();
		o.model = ModelChoice.DIVISION;
		o.tileModel = TilePlacement.TRANSLATION;
		o.tileModelAuto = false;
		return o;
	}

	/** Most folds of the held-out validation; each fold is a full fit. */
	public static final int MAX_FOLDS = 100;

	/**
	 * Refuses what the command line and the Fiji command must not pass, with one line naming the option
	 * as the command line spells it (estimate and fit share these checks).
	 */
	public void validate() {
		if (model == null) throw OverlapLensException.badOption("--model is missing");
		if (objective == null) throw OverlapLensException.badOption("--objective is missing");
		if (regularizer == null) throw OverlapLensException.badOption("--regularizer is missing");
		if (tileModel == null) throw OverlapLensException.badOption("--tile-model is missing");
		for (final org.overlaplens.util.OptionSpec<FitOptions> s : FitOptionSpecs.ALL) s.check(this);
		if (model == ModelChoice.POLYNOMIAL && degree < 2) throw OverlapLensException.badOption("--model polynomial " +
			"needs --degree 2 or more, not " + degree);
		// the choice scores raw-pixel residuals: the paper's D fits one named model with the offsets fixed (its
		// path: --model division --tile-model translation); refused here, before SIFT, not after it
		if (objective == Objective.PAPER && (model == ModelChoice.AUTO || tileModelAuto)) throw OverlapLensException
			.badOption("--objective paper fits one named model with the offsets fixed: add --model division " +
				"--tile-model translation (the method's own path); " + (model == ModelChoice.AUTO ? "--model auto" :
					"--tile-model auto") + " chooses with the reprojection objective only");
		if (model == ModelChoice.SMOOTH && tileModelAuto) throw OverlapLensException.badOption("--tile-model auto " +
			"chooses the placement with --model auto or a family; with --model smooth name the placement");
		if (!Double.isNaN(bendingLambda) && model != ModelChoice.SMOOTH) throw OverlapLensException.badOption(
			"--bending-lambda weighs --model smooth's penalty; it means nothing with --model " + model);
		if (model == ModelChoice.SMOOTH && degree < SmoothField.ORDER) throw OverlapLensException.badOption(
			"--model smooth needs --degree " + SmoothField.ORDER + " or more (its penalty leaves quadratic fields free), " +
			"not " + degree);
		if (model == ModelChoice.SMOOTH && objective != Objective.REPROJECTION) throw OverlapLensException.badOption(
			"--model smooth needs the reprojection objective, not --objective " + objective);
		// found before any work, not by the fit after SIFT (issue 27)
		if (objective == Objective.PAPER && (model == ModelChoice.AUTO || tileModelAuto))
			throw OverlapLensException.badOption((model == ModelChoice.AUTO ? "--model auto" : "--tile-model auto") +
				" needs the reprojection objective");
		if (objective == Objective.PAPER && model != ModelChoice.DIVISION) throw OverlapLensException.badOption(
			"--objective paper fits the division model only (eq. 1-2), not --model " + model);
		if (prior != null && objective != Objective.REPROJECTION) throw OverlapLensException.badOption("--prior " +
			"updates the prior by the reprojection objective; it means nothing with --objective " + objective);
	}

	/**
	 * Sets the four options that are words, as the command line and the Fiji command spell them (any case); an
	 * unknown word is refused with one line naming the option and the words it takes.
	 */
	public void parseChoices(final String model, final String objective, final String regularizer,
		final String tileModel)
	{
		FitOptionSpecs.MODEL.set(this, model);
		FitOptionSpecs.OBJECTIVE.set(this, objective);
		FitOptionSpecs.REGULARIZER.set(this, regularizer);
		FitOptionSpecs.TILE_MODEL.set(this, tileModel);
	}

	/** The {@code --tile-model} word that asks for the placement to be chosen. */
	public static final String TILE_MODEL_AUTO = "auto";

	/** The tile model as the command line spells it: a placement, or auto. */
	public String tileModelLabel() {
		return tileModelAuto ? TILE_MODEL_AUTO : tileModel.label();
	}

	/** An independent copy (every field is a value). */
	public FitOptions copy() {
		try {
			return (FitOptions) clone();
		}
		catch (final CloneNotSupportedException e) {
			throw new AssertionError(e);
		}
	}
}
