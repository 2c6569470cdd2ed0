package org.overlaplens.pipeline;

import java.nio.file.Paths;
import java.util.Arrays;

import org.overlaplens.OverlapLensException;
import org.overlaplens.util.NumberText;
import org.overlaplens.util.OptionSet;
import org.overlaplens.util.OptionSpec;
import org.overlaplens.util.OptionSpec.Kind;

/**
 * Every option of {@code synth} ({@link SynthPipeline.Options}), declared once: the command line and the Fiji
 * command (Make Synthetic Montage) are made from {@link #SET}, and {@link SynthPipeline.Options#validate()}
 * checks its bounds (then what depends on several options: the layout's count, --offset-error against the tile,
 * --center's reach, --distortion against --k and --center).
 */
public final class SynthOptionSpecs {

	public static final String GEOMETRY = "Montage", IMAGES = "Images", DISTORTION_GROUP = "Distortion";

	/** Tile sides synth renders, px. */
	public static final int MIN_TILE = 64, MAX_TILE = 32768;
	/** Most samples per pixel along each axis. */
	public static final int MAX_SUPERSAMPLE = 8;

	private SynthOptionSpecs() {}

	public static final OptionSpec<SynthPipeline.Options> OUT = OptionSpec.<SynthPipeline.Options> of("--out",
		Kind.TEXT, o -> o.out, (o, v) -> o.out = Paths.get(v.toString())).required().label("DIR").group(
			EstimateOptionSpecs.INPUT).help("Output folder.").fiji(Fiji.OUT, Fiji.OUT_TIP);

	public static final OptionSpec<SynthPipeline.Options> TILE = OptionSpec.<SynthPipeline.Options> of("--tile",
		Kind.INTEGER, o -> o.tile, (o, v) -> o.tile = (Integer) v).label("PX").group(GEOMETRY).range(MIN_TILE, false,
			MAX_TILE).help("Tile width, and height unless --tile-height.").fiji(Fiji.TILE, Fiji.TILE_TIP);

	public static final OptionSpec<SynthPipeline.Options> TILE_HEIGHT = OptionSpec.<SynthPipeline.Options> of(
		"--tile-height", Kind.INTEGER, o -> o.tileHeight, (o, v) -> o.tileHeight = (Integer) v).label("PX").group(
			GEOMETRY).range(MIN_TILE, false, MAX_TILE).defaultText("--tile").help("Tile height, for non-square tiles.")
		.fiji(Fiji.TILE_HEIGHT, Fiji.TILE_HEIGHT_TIP);

	public static final OptionSpec<SynthPipeline.Options> LAYOUT = OptionSpec.<SynthPipeline.Options> of("--layout",
		Kind.TEXT, o -> o.columns + "x" + o.rows, SynthOptionSpecs::setLayout).label("CxR").group(GEOMETRY).help(
			"Columns x rows; 2x2 is the report's Table 1 scaled to the tile.").fiji(Fiji.LAYOUT, Fiji.LAYOUT_TIP);

	public static final OptionSpec<SynthPipeline.Options> K = OptionSpec.<SynthPipeline.Options> of("--k",
		Kind.NUMBER, o -> o.k, (o, v) -> o.k = number("--k", v)).label("K").group(DISTORTION_GROUP).defaultText(
			"2e-11 (12288/tile)^2").help("Division-model K in px^-2.").fiji(Fiji.K, Fiji.K_TIP);

	public static final OptionSpec<SynthPipeline.Options> CENTER = OptionSpec.<SynthPipeline.Options> of("--center",
		Kind.TEXT, o -> o.center == null ? null : NumberText.integerOrShortest(o.center[0]) + "," + NumberText
			.integerOrShortest(o.center[1]), (o, v) -> o.center = SynthPipeline.parsePair(v.toString(), "--center"))
		.label("X,Y").group(DISTORTION_GROUP).defaultText("0.52,0.48 x tile").help("Distortion centre in tile pixels, " +
			"at most one tile off the tile.").fiji(Fiji.CENTER, Fiji.CENTER_TIP);

	public static final OptionSpec<SynthPipeline.Options> NOISE = OptionSpec.<SynthPipeline.Options> of("--noise",
		Kind.NUMBER, o -> o.noise, (o, v) -> o.noise = (Double) v).label("SIGMA").group(IMAGES).range(0, false, 1).help(
			"Gaussian noise sd as a fraction of the full grey range.").fiji(Fiji.NOISE, Fiji.NOISE_TIP);

	public static final OptionSpec<SynthPipeline.Options> OFFSET_ERROR = OptionSpec.<SynthPipeline.Options> of(
		"--offset-error", Kind.NUMBER, o -> o.offsetError, (o, v) -> o.offsetError = (Double) v).label("PX").group(
			GEOMETRY).range(0, false, Double.POSITIVE_INFINITY).help("Perturb the offsets written to project.xml by up " +
				"to +-PX per axis, at most half the tile (truth keeps the true ones).").fiji(Fiji.OFFSET_ERROR,
					Fiji.OFFSET_ERROR_TIP);

	/** 8 or 16 (the Fiji command's choices give it as a word). */
	public static final OptionSpec<SynthPipeline.Options> BIT_DEPTH = OptionSpec.<SynthPipeline.Options> of(
		"--bit-depth", Kind.INTEGER, o -> o.bitDepth, SynthOptionSpecs::setBitDepth).label("8|16").group(IMAGES).help(
			"Bits per pixel.").fiji(Fiji.BIT_DEPTH, Fiji.BIT_DEPTH_TIP);

	/** Largest |seed| (checked by {@link SynthPipeline.Options#validate()}: a range would print it as 9.007E15). */
	public static final long MAX_SEED = 1L << 53;

	public static final OptionSpec<SynthPipeline.Options> SEED = OptionSpec.<SynthPipeline.Options> of("--seed",
		Kind.LONG, o -> o.seed, (o, v) -> o.seed = (Long) v).label("N").group(IMAGES).help("Seed of specimen, noise and offsets.").fiji(Fiji.SEED, Fiji.SEED_TIP);

	public static final OptionSpec<SynthPipeline.Options> THREADS = EstimateOptionSpecs
		.<SynthPipeline.Options> threads(o -> o.threads, (o, n) -> o.threads = n, "Rendering threads",
			"Rendering threads; the tiles do not depend on it.").range(1, false, EstimateOptions.MAX_THREADS);

	public static final OptionSpec<SynthPipeline.Options> SUPERSAMPLE = OptionSpec.<SynthPipeline.Options> of(
		"--supersample", Kind.INTEGER, o -> o.supersampling, (o, v) -> o.supersampling = (Integer) v).label("N").group(
			IMAGES).range(1, false, MAX_SUPERSAMPLE).help("Samples per pixel along each axis.");

	public static final OptionSpec<SynthPipeline.Options> TEXTURE = OptionSpec.<SynthPipeline.Options> of(
		"--texture", Kind.TEXT, o -> o.texture, (o, v) -> o.texture = Paths.get(v.toString())).label("DIR").group(
			IMAGES).help("Folder of real EM images (PNG/TIFF) used as a detail layer.");

	public static final OptionSpec<SynthPipeline.Options> DISTORTION = OptionSpec.<SynthPipeline.Options> of(
		"--distortion", Kind.TEXT, o -> o.distortion, (o, v) -> o.distortion = v.toString()).label("FILE.json[#N]")
		.group(DISTORTION_GROUP).help("Render through the N-th (from 0; default 0) real lens calibration in FILE.json " +
			"(render transform specs holding NonLinearCoordinateTransform data) instead of the division model: scaled " +
			"and centred onto the tile, its best-fit affine removed; truth.json's \"distortion\" describes it. Excludes " +
			"--k and --center.").fiji(Fiji.DISTORTION, Fiji.DISTORTION_TIP);

	public static final OptionSpec<SynthPipeline.Options> OVERLAP = OptionSpec.<SynthPipeline.Options> of("--overlap",
		Kind.NUMBER, o -> o.overlap, (o, v) -> o.overlap = number("--overlap", v)).label("F").group(GEOMETRY).range(0,
			false, 0.9).defaultText("2x2 the report's Table 1, other grids about 0.1").help("Overlap of grid neighbours " +
				"as a fraction of the tile: a regular grid, 2x2 too.").fiji(Fiji.OVERLAP, Fiji.OVERLAP_TIP);

	public static final OptionSpec<SynthPipeline.Options> FORCE = OptionSpec.<SynthPipeline.Options> of("--force",
		Kind.FLAG, o -> o.force, (o, v) -> o.force = (Boolean) v).group(EstimateOptionSpecs.INPUT).help("Overwrite an " +
			"existing project in the output folder.").fiji(Fiji.FORCE, Fiji.FORCE_TIP);

	/** synth's options in the order of docs/cli.md's synopsis. */
	public static final OptionSet<SynthPipeline.Options> SET = OptionSet.of(SynthPipeline.Options::new, Arrays.asList(
		OUT, TILE, TILE_HEIGHT, LAYOUT, K, CENTER, NOISE, OFFSET_ERROR, BIT_DEPTH, SEED, SUPERSAMPLE, TEXTURE,
		DISTORTION, OVERLAP, THREADS, FORCE));

	private static void setLayout(final SynthPipeline.Options o, final Object v) {
		final int[] cr = SynthPipeline.parseLayout(v.toString());
		o.columns = cr[0];
		o.rows = cr[1];
	}

	private static void setBitDepth(final SynthPipeline.Options o, final Object v) {
		if (v instanceof Integer) o.bitDepth = (Integer) v;
		else try {
			o.bitDepth = Integer.parseInt(v.toString().trim());
		}
		catch (final NumberFormatException e) {
			throw OverlapLensException.badOption("--bit-depth must be 8 or 16");
		}
	}

	/** A number as the command line gives it, or as a Fiji text field holds it. */
	private static Double number(final String option, final Object v) {
		if (v instanceof Number) return ((Number) v).doubleValue();
		try {
			return Double.valueOf(v.toString().trim());
		}
		catch (final NumberFormatException e) {
			throw OverlapLensException.badOption(option + " '" + v + "' is not a number");
		}
	}

	/** The Fiji dialog's labels and tooltips: constants, as SciJava reads them from annotations. */
	public static final class Fiji {

		private Fiji() {}

		public static final String OUT = "Output folder";
		public static final String OUT_TIP = "Where the tiles, project.xml and truth.json go.";

		public static final String TILE = "Tile size (px)";
		public static final String TILE_TIP = "Tile width, and height unless a tile height is given (64 to 32768 px).";

		public static final String TILE_HEIGHT = "Tile height (px; 0 = square tiles)";
		public static final String TILE_HEIGHT_TIP = "Tile height, for non-square tiles; 0: as wide as high.";

		public static final String LAYOUT = "Layout (columns x rows)";
		public static final String LAYOUT_TIP = "Columns x rows, e.g. 2x2 (the method's Table 1 scaled to the tile) or 3x3.";

		public static final String K = "K (px^-2; empty = the report's regime)";
		public static final String K_TIP = "The division model's K in px^-2. Empty: 2e-11 (12288/tile)^2, the method's " +
			"relative distortion.";

		public static final String CENTER = "Centre X,Y (px; empty = a few percent off the middle)";
		public static final String CENTER_TIP = "The distortion centre in tile pixels, at most one tile off the tile. " +
			"Empty: 0.52, 0.48 times the tile.";

		public static final String NOISE = "Noise (fraction of the grey range)";
		public static final String NOISE_TIP = "Gaussian noise sd as a fraction of the full grey range (0 to 1).";

		public static final String OFFSET_ERROR = "Offset error in the project (px)";
		public static final String OFFSET_ERROR_TIP = "The offsets written to project.xml are off by up to this many " +
			"px per axis (truth.json keeps the true ones); at most half the tile.";

		public static final String BIT_DEPTH = "Bit depth";
		public static final String BIT_DEPTH_TIP = "Bits per pixel of the tiles.";

		public static final String SEED = "Seed";
		public static final String SEED_TIP = "Seed of specimen, noise and offsets (the same seed gives the same tiles).";

		public static final String DISTORTION = "Real lens calibration FILE.json[#index] (empty = the division model " +
			"above)";
		public static final String DISTORTION_TIP = "Render through the N-th lens calibration of a render transform " +
			"spec file instead of the division model.";

		public static final String OVERLAP = "Overlap (fraction of the tile; empty = the default layouts)";
		public static final String OVERLAP_TIP = "Overlap of grid neighbours as a fraction of the tile (0 to 0.9), a " +
			"regular grid. Empty: 2x2 the method's Table 1, other grids about 0.1.";

		public static final String FORCE = "Overwrite an existing project";
		public static final String FORCE_TIP = "Replace the tiles, project.xml and truth.json of an earlier synth in " +
			"the output folder.";
	}
}
