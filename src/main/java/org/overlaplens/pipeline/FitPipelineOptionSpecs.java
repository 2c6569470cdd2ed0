package org.overlaplens.pipeline;

import java.nio.file.Paths;
import java.util.Arrays;
import java.util.function.Function;

import org.overlaplens.OverlapLensException;
import org.overlaplens.fit.FitOptionSpecs;
import org.overlaplens.util.OptionSet;
import org.overlaplens.util.OptionSpec;
import org.overlaplens.util.OptionSpec.Kind;

/**
 * Every option of {@code fit} ({@link FitPipeline.Options}), declared once: its input and output, the fit's
 * group ({@link FitOptionSpecs}, with --prior) and the offset sweep. {@code plan} shares {@link #tileSize}.
 */
public final class FitPipelineOptionSpecs {

	private FitPipelineOptionSpecs() {}

	/** {@code --tile-size W,H} of fit and plan: two integers, 2..2^20 px a side. */
	public static <O> OptionSpec<O> tileSize(final Function<O, int[]> get, final java.util.function.BiConsumer<O, int[]> set) {
		return OptionSpec.<O> of("--tile-size", Kind.TEXT, o -> get.apply(o)[0] + "," + get.apply(o)[1], (o, v) -> set
			.accept(o, parseTileSize(v.toString()))).label("W,H").required().group(EstimateOptionSpecs.INPUT).help("Tile " +
				"size in pixels.");
	}

	/** The largest tile side fit and plan take. */
	public static final int MAX_TILE_SIDE = 1 << 20;

	static int[] parseTileSize(final String text) {
		final String[] s = text.split(",");
		final int w, h;
		try {
			if (s.length != 2) throw new NumberFormatException();
			w = Integer.parseInt(s[0].trim());
			h = Integer.parseInt(s[1].trim());
		}
		catch (final NumberFormatException e) {
			throw OverlapLensException.badOption("--tile-size must be W,H in pixels, e.g. 2048,2048 (got '" + text + "')");
		}
		checkTileSize(w, h);
		return new int[] { w, h };
	}

	/** Refuses a tile size out of 2..{@link #MAX_TILE_SIDE} px a side, naming --tile-size. */
	static void checkTileSize(final int w, final int h) {
		if (w < 2 || h < 2 || w > MAX_TILE_SIDE || h > MAX_TILE_SIDE) throw OverlapLensException.badOption(
			"--tile-size must be 2.." + MAX_TILE_SIDE + " px per side, not " + w + "," + h);
	}

	public static final OptionSpec<FitPipeline.Options> MATCHES = OptionSpec.<FitPipeline.Options> of("matches",
		Kind.TEXT, o -> o.matches, (o, v) -> o.matches = Paths.get(v.toString())).positional(0).required().label(
			"MATCHES.csv").group(EstimateOptionSpecs.INPUT).help("Header tile_a,x_a,y_a,tile_b,x_b,y_b (further " +
				"columns, e.g. estimate's residual_px,inlier, are ignored); raw pixels.");

	public static final OptionSpec<FitPipeline.Options> OUT = OptionSpec.<FitPipeline.Options> of("--out", Kind.TEXT,
		o -> o.out, (o, v) -> o.out = Paths.get(v.toString())).required().label("DIR").group(EstimateOptionSpecs.INPUT)
		.help("Output folder (result.json). A rerun replaces only files an earlier fit wrote there and nobody " +
			"changed since.");

	public static final OptionSpec<FitPipeline.Options> SWEEP_DX = OptionSpec.<FitPipeline.Options> of("--sweep-dx",
		Kind.TEXT, o -> o.sweepDx, (o, v) -> o.sweepDx = SweepRange.parse("--sweep-dx", v.toString())).label(
			"FROM:TO:STEP").group(EstimateOptionSpecs.SWEEP).help("Offset sweep of the second tile (sweep.csv, " +
				"sweep.png); one axis alone sweeps only that one.");

	public static final OptionSpec<FitPipeline.Options> SWEEP_DY = OptionSpec.<FitPipeline.Options> of("--sweep-dy",
		Kind.TEXT, o -> o.sweepDy, (o, v) -> o.sweepDy = SweepRange.parse("--sweep-dy", v.toString())).label(
			"FROM:TO:STEP").group(EstimateOptionSpecs.SWEEP).help("Offset sweep in y.");

	/** fit's options in the order of --help and the docs' table. */
	public static final OptionSet<FitPipeline.Options> SET = OptionSet.of(FitPipeline.Options::new, Arrays.asList(
		MATCHES, tileSize(o -> new int[] { o.width, o.height }, (o, wh) -> {
			o.width = wh[0];
			o.height = wh[1];
		}), OUT), OptionSpec.on(EstimateOptionSpecs.FIT_WITH_PRIOR, o -> o.fit), Arrays.asList(SWEEP_DX, SWEEP_DY));
}
