package org.overlaplens.fit;

import java.util.Arrays;
import java.util.List;

import org.overlaplens.OverlapLensException;
import org.overlaplens.model.TilePlacement;
import org.overlaplens.util.Choices;
import org.overlaplens.util.OptionSpec;
import org.overlaplens.util.OptionSpec.Kind;

/**
 * The fit's options ({@link FitOptions}), declared once for estimate, fit, plan, the Fiji command and the Spark
 * job: the group "Model and fit" of their option sets. The order is result.json's.
 */
public final class FitOptionSpecs {

	public static final String GROUP = "Model and fit";

	private FitOptionSpecs() {}

	public static final OptionSpec<FitOptions> MODEL = OptionSpec.<FitOptions> of("--model", Kind.WORD, o -> o.model,
		(o, v) -> o.model = OptionSpec.word("--model", v, ModelChoice.values())).label("M").group(GROUP).words(Choices
			.labels(ModelChoice.values())).key("model").help("The lens model (smooth: " +
				"the polynomial of --degree with a bending-energy penalty over the whole tile; auto: chosen by spatial " +
				"cross-validation over tile blocks plus each correction's uncertainty over the tile, the simplest within " +
				"noise of the best, polynomial degree 2..--degree). The method report's own path: --model division " +
				"--tile-model translation.").fiji(Fiji.MODEL, Fiji.MODEL_TIP);

	public static final OptionSpec<FitOptions> OBJECTIVE = OptionSpec.<FitOptions> of("--objective", Kind.WORD,
		o -> o.objective, (o, v) -> o.objective = OptionSpec.word("--objective", v, Objective.values())).label("O")
		.group(GROUP).words(Choices.labels(Objective.values())).key("objective").help("reprojection: raw-pixel " +
			"residuals, offsets estimated jointly; paper: the report's eq. 3-6, offsets fixed.")
				.fiji(Fiji.OBJECTIVE, Fiji.OBJECTIVE_TIP);

	public static final OptionSpec<FitOptions> REGULARIZER = OptionSpec.<FitOptions> of("--regularizer", Kind.WORD,
		o -> o.regularizer, (o, v) -> o.regularizer = OptionSpec.word("--regularizer", v, Regularizer.values()))
		.label("R").group(GROUP).words(Choices.labels(Regularizer.values())).key("regularizer").help("The regulariser of the centre " +
			"for the paper objective and the sweep (the report's eq. 4-6).")
				.fiji(Fiji.REGULARIZER, Fiji.REGULARIZER_TIP);

	public static final OptionSpec<FitOptions> LAMBDA = OptionSpec.<FitOptions> of("--lambda", Kind.NUMBER,
		o -> o.lambda, (o, v) -> o.lambda = (Double) v).label("L").group(GROUP).range(0, false, Double.POSITIVE_INFINITY)
		.key("lambda").help("Regularizer weight.").fiji(Fiji.LAMBDA, Fiji.LAMBDA_TIP);

	public static final OptionSpec<FitOptions> TILE_MODEL = OptionSpec.<FitOptions> of("--tile-model", Kind.WORD,
		FitOptions::tileModelLabel, FitOptionSpecs::setTileModel).label("T").group(GROUP).words(tileModelWords()).key(
			"tile_model").help("Each tile's placement (auto: chosen as --model " +
				"auto chooses; the method's: translation).").fiji(Fiji.TILE_MODEL, Fiji.TILE_MODEL_TIP);

	/** Degrees of the polynomial family and of the NonLinearTransform written to TrakEM2 and render. */
	public static final int MIN_DEGREE = 1, MAX_DEGREE = 12;

	public static final OptionSpec<FitOptions> DEGREE = OptionSpec.<FitOptions> of("--degree", Kind.INTEGER,
		o -> o.degree, (o, v) -> o.degree = (Integer) v).label("D").group(GROUP).range(MIN_DEGREE, false, MAX_DEGREE)
		.key("degree").help("Polynomial degree of the polynomial model (auto: the highest tried) and of the " +
			"NonLinearTransform written to TrakEM2.").fiji(Fiji.DEGREE, Fiji.DEGREE_TIP);

	public static final OptionSpec<FitOptions> BENDING_LAMBDA = OptionSpec.<FitOptions> of("--bending-lambda",
		Kind.NUMBER, o -> Double.isNaN(o.bendingLambda) ? null : o.bendingLambda, FitOptionSpecs::setBendingLambda)
		.label("L").group(GROUP).range(0, false, Double.POSITIVE_INFINITY).defaultText("by cross-validation over 1e-7..1")
		.key("bending_lambda", o -> Double.isNaN(o.bendingLambda) ? OptionSpec.OMIT : o.bendingLambda).help("Weight " +
			"of --model smooth's bending penalty relative to the data (1: as strong as all matches together).");

	public static final OptionSpec<FitOptions> FOLDS = OptionSpec.<FitOptions> of("--folds", Kind.INTEGER,
		o -> o.folds, (o, v) -> o.folds = (Integer) v).label("K").group(GROUP).range(2, false, FitOptions.MAX_FOLDS)
		.key("folds").help("Folds of the held-out validation.").fiji(Fiji.FOLDS, Fiji.FOLDS_TIP);

	public static final OptionSpec<FitOptions> SEED = OptionSpec.<FitOptions> of("--seed", Kind.LONG, o -> o.seed,
		(o, v) -> o.seed = (Long) v).label("N").group(GROUP).key("seed").help("Seed of every random choice.")
			.fiji(Fiji.SEED, Fiji.SEED_TIP);

	/** The group, in result.json's order. */
	public static final List<OptionSpec<FitOptions>> ALL = Arrays.asList(MODEL, OBJECTIVE, REGULARIZER, LAMBDA,
		TILE_MODEL, DEGREE, BENDING_LAMBDA, FOLDS, SEED);

	private static List<String> tileModelWords() {
		final List<String> w = new java.util.ArrayList<>(Choices.labels(TilePlacement.values()));
		w.add(FitOptions.TILE_MODEL_AUTO);
		return w;
	}

	private static void setTileModel(final FitOptions o, final Object v) {
		final String text = v.toString();
		o.tileModelAuto = FitOptions.TILE_MODEL_AUTO.equalsIgnoreCase(text);
		final TilePlacement t = o.tileModelAuto ? TilePlacement.TRANSLATION : Choices.find(TilePlacement.values(), text);
		if (t == null) throw OverlapLensException.badOption("--tile-model '" + text + "': expected one of " + String
			.join(", ", tileModelWords()));
		o.tileModel = t;
	}

	private static void setBendingLambda(final FitOptions o, final Object v) {
		// NaN means "by cross-validation" inside; a NaN typed on the command line is refused, not read as that
		final double x = (Double) v;
		if (Double.isNaN(x)) throw OverlapLensException.badOption("--bending-lambda must be a finite number >= 0, not NaN");
		o.bendingLambda = x;
	}

	/** The Fiji dialog's labels and tooltips: constants, as SciJava reads them from annotations. */
	public static final class Fiji {

		private Fiji() {}

		public static final String MODEL = "Lens model";
		public static final String MODEL_TIP = "auto (default): chosen by spatial cross-validation, see below; " +
			"division with tile model translation: the method's own path, its one-parameter radial model; " +
			"smooth: the polynomial of the degree with a bending penalty over the whole tile, its weight by " +
			"cross-validation; auto: chosen by spatial cross-validation over blocks of the tile plus each " +
			"correction's uncertainty over the tile (the simplest within one standard error of the best, its " +
			"uncertainty bounded).";

		public static final String OBJECTIVE = "Objective";
		public static final String OBJECTIVE_TIP = "reprojection: raw-pixel residuals with the offsets estimated " +
			"jointly (recommended); paper: the method's mean distance D (eq. 3), offsets fixed.";

		public static final String REGULARIZER = "Regularizer (paper objective)";
		public static final String REGULARIZER_TIP = "The method's regularisers of the centre (eq. 4-6), for the " +
			"paper objective and the sweep.";

		public static final String LAMBDA = "Regularizer weight lambda";
		public static final String LAMBDA_TIP = "Weight of the regulariser (finite, >= 0).";

		public static final String TILE_MODEL = "Tile model";
		public static final String TILE_MODEL_TIP = "How each tile may be placed: auto (default): chosen by " +
			"spatial cross-validation over blocks of the tile; translation for tiles as the microscope took them " +
			"(the method's); rigid, similarity or affine after a montage alignment rotated or scaled them.";

		public static final String DEGREE = "Degree of the NonLinearTransform";
		public static final String DEGREE_TIP = "Polynomial degree of the correction written to TrakEM2 (and of " +
			"the polynomial model).";

		public static final String FOLDS = "Folds of the held-out validation";
		public static final String FOLDS_TIP = "k of the k-fold held-out residual (each fold is a fit).";

		public static final String SEED = "Seed";
		public static final String SEED_TIP = "Seed of every random choice (the same seed gives the same result).";
	}
}
