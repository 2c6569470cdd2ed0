package org.overlaplens.cli;

import org.overlaplens.OverlapLensException;
import org.overlaplens.fit.FitOptions;

import picocli.CommandLine.Option;

/**
 * The fit's options, shared by {@code estimate} and {@code fit} (mixed in): defaults from
 * {@link FitOptions}, words parsed into its enums with one line naming the option when unknown.
 */
public final class FitArguments {

	private static final FitOptions DEFAULTS = new FitOptions();

	@Option(names = "--model", paramLabel = "M", description = "division|division2|brown|polynomial|smooth|auto " +
		"(smooth: the polynomial of --degree with a bending-energy penalty over the whole tile; auto: chosen by " +
		"spatial cross-validation over tile blocks plus each correction's uncertainty over the tile, the simplest " +
		"within noise of the best, polynomial degree 2..--degree; default: ${DEFAULT-VALUE}). The method report's own " +
		"path: --model division --tile-model translation.")
	String model = DEFAULTS.model.toString();

	@Option(names = "--objective", paramLabel = "O", description = "reprojection (raw-pixel residuals, offsets " +
		"estimated jointly) | paper (the report's eq. 3-6, offsets fixed) (default: ${DEFAULT-VALUE}).")
	String objective = DEFAULTS.objective.toString();

	@Option(names = "--regularizer", paramLabel = "R", description = "none|r1|r2|r4 for the paper objective and the " +
		"sweep (default: ${DEFAULT-VALUE}).")
	String regularizer = DEFAULTS.regularizer.toString();

	@Option(names = "--lambda", paramLabel = "L", description = "Regularizer weight (default: ${DEFAULT-VALUE}).")
	double lambda = DEFAULTS.lambda;

	@Option(names = "--tile-model", paramLabel = "T", description = "translation|rigid|similarity|affine|auto placement " +
		"per tile (auto: chosen as --model auto chooses; default: ${DEFAULT-VALUE}; the method's: translation).")
	String tileModel = DEFAULTS.tileModelLabel();

	@Option(names = "--bending-lambda", paramLabel = "L", description = "Weight of --model smooth's bending " +
		"penalty relative to the data (1: as strong as all matches together; default: chosen by spatial " +
		"cross-validation over 1e-7..1).")
	Double bendingLambda;

	@Option(names = "--degree", paramLabel = "D", description = "Polynomial degree of the polynomial model and of the " +
		"NonLinearTransform written to TrakEM2 (default: ${DEFAULT-VALUE}).")
	int degree = DEFAULTS.degree;

	@Option(names = "--folds", paramLabel = "K", description = "Folds of the held-out validation, 2..100 (default: " +
		"${DEFAULT-VALUE}).")
	int folds = DEFAULTS.folds;

	@Option(names = "--seed", paramLabel = "N", description = "Seed of every random choice (default: " +
		"${DEFAULT-VALUE}).")
	long seed = DEFAULTS.seed;

	@Option(names = "--prior", paramLabel = "FILE", description = "An earlier calibration of this camera to update " +
		"rather than fit afresh: a render lens transform spec (NonLinearCoordinateTransform, alone or with its " +
		"AffineModel2D; FILE.json#N picks the N-th of a collection), a TrakEM2 NonLinearTransform data string file, or " +
		"an earlier result.json. The verdict says prior_holds, drifted or prior_contradicted (docs/cli.md).")
	String prior;

	/** The parsed values into {@code f}; unknown words are refused here, bounds by {@link FitOptions#validate()}. */
	void into(final FitOptions f) {
		f.parseChoices(model, objective, regularizer, tileModel);
		f.lambda = lambda;
		f.degree = degree;
		// NaN means "by cross-validation" inside; a NaN typed on the command line is refused, not read as that
		if (bendingLambda != null && bendingLambda.isNaN()) throw OverlapLensException.badOption(
			"--bending-lambda must be a finite number >= 0, not NaN");
		f.bendingLambda = bendingLambda == null ? Double.NaN : bendingLambda;
		f.folds = folds;
		f.seed = seed;
		if (prior != null) f.prior = org.overlaplens.pipeline.PriorFile.read(prior);
	}
}
