package org.overlaplens.sift;

import java.util.Arrays;
import java.util.List;

import org.overlaplens.util.Choices;
import org.overlaplens.util.OptionSpec;
import org.overlaplens.util.OptionSpec.Kind;

/** SIFT's options ({@link SiftParameters}) as estimate, features and the Fiji command take them: the group "SIFT". */
public final class SiftOptionSpecs {

	public static final String GROUP = "SIFT";

	private SiftOptionSpecs() {}

	public static final OptionSpec<SiftParameters> UPSAMPLE = OptionSpec.<SiftParameters> of("--upsample", Kind.FLAG,
		p -> p.upsample, (p, v) -> p.upsample = (Boolean) v).group(GROUP).key("upsample").help("Double each overlap " +
			"(or image) first, as OpenCV's SIFT does by default: more, finer features on small or low-contrast tiles " +
			"(up to about 2048 px); about 4x the SIFT time and memory.").fiji(Fiji.UPSAMPLE, Fiji.UPSAMPLE_TIP);

	public static final OptionSpec<SiftParameters> CONTRAST_THRESHOLD = OptionSpec.<SiftParameters> of(
		"--contrast-threshold", Kind.NUMBER, p -> p.contrastThreshold, (p, v) -> p.contrastThreshold = (Double) v).label(
			"C").group(GROUP).rangeBelow(0, 1).key("contrast_threshold").help("SIFT's contrast threshold on [0,1] " +
				"intensities, OpenCV's convention; lower finds more features in flat, low-contrast images.")
					.fiji(Fiji.CONTRAST_THRESHOLD, Fiji.CONTRAST_THRESHOLD_TIP);

	public static final OptionSpec<SiftParameters> FEATURES = OptionSpec.<SiftParameters> of("--features", Kind.WORD,
		p -> p.features, (p, v) -> p.features = OptionSpec.word("--features", v, FeatureSource.values())).label("F")
		.group(GROUP).words(Choices.labels(FeatureSource.values())).key("features", p -> p.features ==
			FeatureSource.OVERLAPLENS ? OptionSpec.OMIT : p.features.toString()).help("Whose SIFT " +
				"finds the features; mpicbg: mpicbg's FloatArray2DSIFT (TrakEM2's; Fiji ships it, elsewhere it must be " +
				"on the class path), at full resolution, its own thresholds and orientations; same matching, fit and " +
				"verdict.").fiji(Fiji.FEATURES, Fiji.FEATURES_TIP);

	/** features only: all orientations 0 or Lowe's dominant ones. */
	public static final OptionSpec<SiftParameters> UPRIGHT = OptionSpec.<SiftParameters> of("--upright", Kind.FLAG,
		p -> p.upright, (p, v) -> p.upright = (Boolean) v).group(GROUP).negatable().help("All orientations 0 (tiles " +
			"of one camera share orientation). --no-upright assigns Lowe's dominant orientations.");

	/** estimate's SIFT options, in result.json's order. */
	public static final List<OptionSpec<SiftParameters>> ESTIMATE = Arrays.asList(UPSAMPLE, CONTRAST_THRESHOLD,
		FEATURES);

	/** The Fiji dialog's labels and tooltips: constants, as SciJava reads them from annotations. */
	public static final class Fiji {

		private Fiji() {}

		public static final String UPSAMPLE = "Upsample (small, low-contrast tiles; slower)";
		public static final String UPSAMPLE_TIP = "Double each overlap before SIFT (as OpenCV does by default): " +
			"about 4x the features on tiles up to about 2048 px, about 4x the SIFT time.";

		public static final String CONTRAST_THRESHOLD = "SIFT contrast threshold";
		public static final String CONTRAST_THRESHOLD_TIP = "SIFT's contrast threshold on [0,1] intensities " +
			"(OpenCV's convention); lower finds more features in flat images.";

		public static final String FEATURES = "Features (whose SIFT)";
		public static final String FEATURES_TIP = "overlaplens: the plugin's own SIFT; mpicbg: mpicbg's " +
			"FloatArray2DSIFT (TrakEM2's, shipped with Fiji) at full resolution, its own thresholds and " +
			"orientations. Matching, fit and verdict are the same after either.";
	}
}
