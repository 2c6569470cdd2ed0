package org.overlaplens.pipeline;

import java.nio.file.Path;
import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.BiConsumer;
import java.util.function.Function;

import org.overlaplens.OverlapLensException;
import org.overlaplens.fit.LensFit;
import org.overlaplens.io.ResultJson;
import org.overlaplens.io.NonLinearTransformJson;
import org.overlaplens.util.AtomicFiles;
import org.overlaplens.util.Encoder;
import org.overlaplens.util.Json;
import org.overlaplens.io.MatchesCsv;
import org.overlaplens.match.PointMatch;
import org.overlaplens.plot.Png;
import org.overlaplens.trakem2.NonLinearTransformFit;

/**
 * One camera, one model over several montages that no match links (the layers of a project): the matches
 * of all of them (tile ids unique over the montages) fitted together by the same estimator as estimate,
 * each montage's gauge fixed by its own fixed tile. Writes DIR/matches.csv and DIR/result.json (result.json
 * last, with the TrakEM2 transform, so apply can use it).
 */
public final class PooledFit {

	private PooledFit() {}

	/**
	 * @param fixed the first montage's fixed tile; {@code alsoFixed} one per further montage
	 * @param extra entries added to result.json (e.g. the layers and their own models)
	 */
	public static LensFit run(final List<PointMatch> matches, final Map<String, int[]> sizes,
		final Map<String, double[]> initial, final String fixed, final Collection<String> alsoFixed,
		final EstimateOptions o, final Path outDir, final Map<String, Object> extra)
	{
		return run(matches, new TileSet(sizes, initial, fixed, alsoFixed), o, outDir, extra);
	}

	/**
	 * The same, and the lens over the dataset: each layer's own fit (z[i] -> layerFits[i]) beside the pooled one
	 * in DIR/lens_by_layer.csv and DIR/lens_by_layer.png ({@link LensByLayer}), the layers whose model differs
	 * from the others' beyond their uncertainty in result.json's "layers_differing" (z; empty when none).
	 */
	public static LensByLayer run(final List<PointMatch> matches, final Map<String, int[]> sizes,
		final Map<String, double[]> initial, final String fixed, final Collection<String> alsoFixed,
		final EstimateOptions o, final Path outDir, final Map<String, Object> extra, final List<Double> z,
		final List<LensFit> layerFits)
	{
		return run(matches, sizes, initial, fixed, alsoFixed, o, into(outDir), extra, z, layerFits);
	}

	/**
	 * The same into an output folder (estimate --all-layers' DIR): the files are staged there and appear when
	 * the caller's run succeeds ({@link OutputFolder#record}).
	 */
	public static LensByLayer run(final List<PointMatch> matches, final Map<String, int[]> sizes,
		final Map<String, double[]> initial, final String fixed, final Collection<String> alsoFixed,
		final EstimateOptions o, final OutputFolder folder, final Map<String, Object> extra, final List<Double> z,
		final List<LensFit> layerFits)
	{
		return run(matches, sizes, initial, fixed, alsoFixed, o, folder::write, extra, z, layerFits);
	}

	private static LensByLayer run(final List<PointMatch> matches, final Map<String, int[]> sizes,
		final Map<String, double[]> initial, final String fixed, final Collection<String> alsoFixed,
		final EstimateOptions o, final BiConsumer<String, Encoder> at, final Map<String, Object> extra, final List<Double> z,
		final List<LensFit> layerFits)
	{
		final LensByLayer[] byLayer = new LensByLayer[1];
		final List<String> layerFixed = new java.util.ArrayList<>();
		layerFixed.add(fixed);
		layerFixed.addAll(alsoFixed);
		// the layers that differ from the others are left out of the pool (PooledLayers)
		final PooledLayers pool = PooledLayers.choose(matches, sizes, initial, layerFixed, z, layerFits, (m, t) -> fit(m,
			t, o));
		run(pool.matches, PooledLayers.tiles(pool.sizes, pool.initial, pool.fixed), o, at, extra, fit -> {
			byLayer[0] = LensByLayer.of(fit, z, layerFits);
			at.accept(LENS_BY_LAYER_CSV, byLayer[0].csv());
			at.accept(LENS_BY_LAYER_PNG, Encoder.of(Png.encode(byLayer[0].figure())));
			final Map<String, Object> more = new LinkedHashMap<>();
			more.put("layers_differing", byLayer[0].differing());
			more.putAll(pool.resultEntries(fit, fit.warnings));
			return more;
		});
		return byLayer[0];
	}

	public static final String LENS_BY_LAYER_CSV = "lens_by_layer.csv", LENS_BY_LAYER_PNG = "lens_by_layer.png";

	/** @param tiles every layer's tiles, each layer's gauge fixed by its own fixed tile */
	public static LensFit run(final List<PointMatch> matches, final TileSet tiles, final EstimateOptions o,
		final Path outDir, final Map<String, Object> extra)
	{
		return run(matches, tiles, o, into(outDir), extra, fit -> java.util.Collections.<String, Object> emptyMap());
	}

	/** @param before more files written after the fit, before result.json; returns more result.json entries */
	private static LensFit run(final List<PointMatch> matches, final TileSet tiles, final EstimateOptions o,
		final BiConsumer<String, Encoder> at, final Map<String, Object> extra,
		final Function<LensFit, Map<String, Object>> before)
	{
		final LensFit fit = fit(matches, tiles, o);
		final int[] tile = tiles.tileSize();
		// first: it may add warnings to the fit's
		final Map<String, Object> more = before.apply(fit);
		final Map<String, Object> result = ResultJson.build(fit, NonLinearTransformJson.of(NonLinearTransformFit.fit(
			fit.model, tile[0], tile[1], o.fit.degree)));
		result.putAll(extra);
		result.putAll(more);
		result.put("options", o.toMap());
		at.accept("matches.csv", MatchesCsv.encode(matches, fit.matchResiduals()));
		at.accept("result.json", Encoder.utf8(Json.write(result)));
		return fit;
	}

	/** Output name -> file of that name in {@code dir}, each written whole through {@link AtomicFiles}. */
	private static BiConsumer<String, Encoder> into(final Path dir) {
		return (name, content) -> AtomicFiles.write(dir.resolve(name), content);
	}

	/** The pooled fit; a problem of the data is one of the project's layers (named), an option error stays one. */
	static LensFit fit(final List<PointMatch> matches, final TileSet tiles, final EstimateOptions o) {
		try {
			return tiles.fit(matches, o.fitOptions());
		}
		catch (final OverlapLensException e) {
			if (e.kind() == OverlapLensException.Kind.BAD_OPTION) throw e;
			throw OverlapLensException.inFile(e.kind(), o.project, "pooled fit over the layers: " + e.getMessage());
		}
	}
}
