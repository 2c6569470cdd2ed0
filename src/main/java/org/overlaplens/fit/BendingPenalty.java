package org.overlaplens.fit;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The smooth field's bending-energy penalty as fitted ({@link SmoothField}): its weight, how it was chosen and
 * what the spatial cross-validation saw at each weight. result.json's {@code model.bending_energy}.
 * <p>
 * The weight is relative: lambda = relative x trace(J^T J, model block) / trace(B), J^T J at the start of the
 * fit (identity model, initial placements), so that a relative weight of 1 makes the penalty as strong as all
 * matches together, whatever their number and the tile size.
 */
final class BendingPenalty {

	/** How {@link #relative} was chosen. */
	static final String BY_CV = "spatial cross-validation, the largest within one standard error of the best";
	static final String BY_OPTION = "--bending-lambda";

	/** The relative weight, and lambda itself (the multiplier of c^T B c in the sum of squared px residuals). */
	final double relative, lambda;
	final String chosenBy;
	/** Effective parameters trace((J^T J + lambda B)^-1 J^T J) over model and placements, and the model's part. */
	final double effectiveParameters, effectiveModelParameters;
	/** Per relative weight tried (empty when given): the CV rms (px) and one standard error of its mean square. */
	final double[] grid, cvRmsPx, cvSePx2;
	/** The penalty's bias at the final solution ({@link CorrectionUncertainty} folds it in), or null (weight 0). */
	final PenaltyBias bias;

	BendingPenalty(final double relative, final double lambda, final String chosenBy, final double effective,
		final double effectiveModel, final double[] grid, final double[] cvRmsPx, final double[] cvSePx2)
	{
		this(relative, lambda, chosenBy, effective, effectiveModel, grid, cvRmsPx, cvSePx2, null);
	}

	private BendingPenalty(final double relative, final double lambda, final String chosenBy, final double effective,
		final double effectiveModel, final double[] grid, final double[] cvRmsPx, final double[] cvSePx2,
		final PenaltyBias bias)
	{
		this.relative = relative;
		this.lambda = lambda;
		this.chosenBy = chosenBy;
		this.effectiveParameters = effective;
		this.effectiveModelParameters = effectiveModel;
		this.grid = grid;
		this.cvRmsPx = cvRmsPx;
		this.cvSePx2 = cvSePx2;
		this.bias = bias;
	}

	/** The same penalty with its effective parameters and its bias at the final solution. */
	BendingPenalty atSolution(final double effective, final double effectiveModel, final PenaltyBias bias) {
		return new BendingPenalty(relative, lambda, chosenBy, effective, effectiveModel, grid, cvRmsPx, cvSePx2, bias);
	}

	Map<String, Object> toJson() {
		final Map<String, Object> m = new LinkedHashMap<>();
		m.put("definition", "lambda x sum over both components of the integral over the tile of U_XXX^2 + 3 U_XXY^2 + " +
			"3 U_XYY^2 + U_YYY^2 (normalised coordinates and displacement; quadratic fields are free) added to the sum " +
			"of squared px residuals; lambda = lambda_relative x trace(J^T J, model block) / trace(B)");
		m.put("lambda_relative", relative);
		m.put("lambda", lambda);
		m.put("chosen_by", chosenBy);
		m.put("effective_parameters", effectiveParameters);
		m.put("effective_model_parameters", effectiveModelParameters);
		if (grid.length > 0) {
			final List<Object> l = new ArrayList<>();
			for (int i = 0; i < grid.length; i++) {
				final Map<String, Object> e = new LinkedHashMap<>();
				e.put("lambda_relative", grid[i]);
				e.put("cv_rms_px", cvRmsPx[i]);
				e.put("cv_standard_error_px2", cvSePx2[i]);
				l.add(e);
			}
			m.put("cross_validation", l);
		}
		return m;
	}
}
