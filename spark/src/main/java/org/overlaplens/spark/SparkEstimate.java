package org.overlaplens.spark;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.function.Function;
import java.util.function.ToIntFunction;

import org.apache.spark.api.java.JavaSparkContext;
import org.overlaplens.OverlapLensException;
import org.overlaplens.fit.LensFit;
import org.overlaplens.io.MatchesCsv;
import org.overlaplens.match.PointMatch;
import org.overlaplens.pipeline.EstimateOptions;
import org.overlaplens.pipeline.EstimatePipeline;
import org.overlaplens.pipeline.EstimateResult;
import org.overlaplens.pipeline.OutputFolder;
import org.overlaplens.pipeline.PooledFit;
import org.overlaplens.pipeline.Progress;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2Layer;
import org.overlaplens.trakem2.TrakEM2ProjectReader;
import org.overlaplens.util.AtomicFiles;
import org.overlaplens.util.Parallel;

/**
 * estimate on Spark: the single-machine {@link EstimatePipeline} with {@link SparkMatching} as its backend,
 * so the driver solves the offsets, runs the fit with the same estimator code and writes the same outputs.
 * With all layers, each layer with two or more patches is estimated on its own into DIR/layer-Z/.
 */
public final class SparkEstimate {

	/** What --all-layers writes into DIR itself (each layer's files go to its own layer folder). */
	private static final String[] POOLED_OUTPUTS = { "result.json", "matches.csv", "error.txt",
		PooledFit.LENS_BY_LAYER_CSV, PooledFit.LENS_BY_LAYER_PNG };

	private SparkEstimate() {}

	/** One layer (the one the options name, or the first with two or more patches), outputs in DIR. */
	public static EstimateResult run(final JavaSparkContext sc, final EstimateOptions o, final Progress progress) {
		return new EstimatePipeline(o, progress, new SparkMatching(sc)).run();
	}

	/**
	 * Every layer with two or more patches, each into DIR/layer-Z/ (the same outputs as estimate --layer Z),
	 * then one model pooled over the layers (one camera): their matches with tile ids made unique per layer
	 * ("Z/oid") fitted together, each layer's gauge fixed by its own fixed tile, into DIR/result.json and
	 * DIR/matches.csv. Independent layers run at once where the cluster has cores for them ({@link
	 * #layersInFlight}); within a layer all tiles and pairs are distributed.
	 */
	public static Pooled runAllLayers(final JavaSparkContext sc, final EstimateOptions o, final Progress progress) {
		// a failed layer cancels the others' Spark jobs, so they end (one line, not a trace each) before sc stops
		return runAllLayers(o, progress, layers -> layersInFlight(sc, layers), lo -> run(sc, lo, progress),
			sc::cancelAllJobs);
	}

	/**
	 * The same with each layer estimated by {@code layer} ({@code inFlight} of them at once): the tests pool
	 * single-machine runs this way, to compare the cluster's pooled outputs with one machine's.
	 */
	static Pooled runAllLayers(final EstimateOptions o, final Progress progress,
		final ToIntFunction<List<TrakEM2Layer>> inFlight, final Function<EstimateOptions, EstimateResult> layer)
	{
		return runAllLayers(o, progress, inFlight, layer, () -> {});
	}

	/** @param cancelOthers called when a layer fails, before the layers still running are waited for */
	static Pooled runAllLayers(final EstimateOptions o, final Progress progress,
		final ToIntFunction<List<TrakEM2Layer>> inFlight, final Function<EstimateOptions, EstimateResult> layer,
		final Runnable cancelOthers)
	{
		if (o.layer != null) throw new OverlapLensException("--all-layers and --layer exclude each other");
		if (o.tiles != null || o.tileNames != null) throw new OverlapLensException("--all-layers uses all patches of each layer; drop --tiles");
		if (o.sweepDx != null) throw new OverlapLensException("--all-layers does not sweep; sweep one layer with --layer");
		// as estimate: never replace the project; the earlier pooled outputs are replaced only by a run that succeeds
		for (final String name : POOLED_OUTPUTS)
			if (AtomicFiles.sameFile(o.project, o.outDir.resolve(name))) throw OverlapLensException.inFile(o.project,
				"is " + name + " in the output folder " + o.outDir + ", which --all-layers replaces; choose another --out");
		final OutputFolder folder = OutputFolder.open(o.outDir, "estimate", Arrays.asList(POOLED_OUTPUTS));
		try {
			folder.removeEarlierOutputs();
			final Pooled p = pool(o, progress, inFlight, layer, folder, cancelOthers);
			folder.record();
			return p;
		}
		catch (final RuntimeException e) {
			folder.failed("estimate --all-layers failed: " + (e instanceof OverlapLensException ? e.getMessage() : e
				.toString()));
			throw e;
		}
		finally {
			folder.close();
		}
	}

	private static Pooled pool(final EstimateOptions o, final Progress progress,
		final ToIntFunction<List<TrakEM2Layer>> layersInFlight, final Function<EstimateOptions, EstimateResult> layer,
		final OutputFolder folder, final Runnable cancelOthers)
	{
		final List<TrakEM2Layer> layers = new ArrayList<>();
		for (final TrakEM2Layer l : TrakEM2ProjectReader.read(o.project).layers())
			if (l.patches().size() >= 2) layers.add(l);
		if (layers.isEmpty()) throw OverlapLensException.inFile(o.project,
			"no layer has two or more patches, so there are no overlaps to measure");
		final List<EstimateResult> results = new ArrayList<>();
		final List<Object> summary = new ArrayList<>();
		final List<PointMatch> pooled = new ArrayList<>();
		final Map<String, int[]> sizes = new LinkedHashMap<>();
		final Map<String, double[]> initial = new LinkedHashMap<>();
		final List<String> fixed = new ArrayList<>();
		final List<EstimateOptions> options = new ArrayList<>();
		for (final TrakEM2Layer l : layers) {
			final EstimateOptions lo = o.copy();
			lo.layer = l.z;
			lo.outDir = o.outDir.resolve(layerFolder(l.z));
			options.add(lo);
		}
		final int inFlight = layersInFlight.applyAsInt(layers);
		if (inFlight > 1) progress.stage("layers", layers.size() + " layers, " + inFlight + " at a time");
		// each layer is its own pipeline writing its own folder; they are pooled in layer order, so the
		// result does not depend on which finished first
		final List<EstimateResult> done = new ArrayList<>();
		// (closing the pool waits for the layers still running: none goes on once the failure is reported)
		try (Parallel parallel = new Parallel(inFlight)) {
			try {
				parallel.inOrder(layers.size(), i -> {
					progress.stage("layer", "z=" + fmt(layers.get(i).z) + " -> " + options.get(i).outDir);
					return layer.apply(options.get(i));
				}, (i, r) -> done.add(r));
			}
			catch (final RuntimeException | Error e) {
				cancelOthers.run();
				throw e;
			}
		}
		for (int i = 0; i < layers.size(); i++) {
			final TrakEM2Layer l = layers.get(i);
			final EstimateOptions lo = options.get(i);
			final EstimateResult r = done.get(i);
			results.add(r);
			final Map<String, Object> s = new LinkedHashMap<>();
			s.put("z", l.z);
			s.put("folder", layerFolder(l.z));
			s.put("model", r.resultJson().get("model"));
			summary.add(s);
			final String p = fmt(l.z) + "/";
			for (final PointMatch m : MatchesCsv.read(lo.outDir.resolve("matches.csv")))
				pooled.add(new PointMatch(p + m.tileA, m.xa, m.ya, p + m.tileB, m.xb, m.yb));
			// the layer's own fit places its tiles: the pooled fit starts there, the layer's fixed tile stays
			for (final TrakEM2Patch t : l.patches()) sizes.put(p + t.oid, new int[] { t.oWidth, t.oHeight });
			for (final Map.Entry<String, double[]> e : r.fit().offsets.entrySet()) initial.put(p + e.getKey(), e.getValue());
			fixed.add(p + r.fit().fixedTile);
		}
		final Map<String, Object> extra = new LinkedHashMap<>();
		extra.put("layers", summary);
		progress.stage("pooled", "one model over " + layers.size() + " layers, " + pooled.size() + " matches");
		final List<Double> zs = new ArrayList<>();
		final List<LensFit> layerFits = new ArrayList<>();
		for (int i = 0; i < layers.size(); i++) {
			zs.add(layers.get(i).z);
			layerFits.add(results.get(i).fit());
		}
		// also DIR/lens_by_layer.csv and .png: each layer's model against the others'
		final LensFit fit = PooledFit.run(pooled, sizes, initial, fixed.get(0), fixed.subList(1, fixed.size()), o,
			folder, extra, zs, layerFits).pooled;
		progress.stage("pooled", fit.model.type() + " " + Arrays.toString(fit.model.reportNames()) + " = " + Arrays
			.toString(fit.modelValues) + " -> " + o.outDir.resolve("result.json"));
		return new Pooled(fit, results);
	}

	/** Setting for how many layers run at once (default: as many as fill the cluster's cores, at least 2). */
	static final String LAYERS_IN_FLIGHT = "spark.overlaplens.layersInFlight";

	/**
	 * Layers run at once: a layer keeps at most one core per tile busy (SIFT, then its pairs) and leaves the
	 * executors idle while the driver fits it, so enough layers to fill the cores, and at least two so one
	 * layer's fit overlaps the next one's features.
	 */
	static int layersInFlight(final JavaSparkContext sc, final List<TrakEM2Layer> layers) {
		int tiles = 1;
		for (final TrakEM2Layer l : layers) tiles = Math.max(tiles, l.patches().size());
		final int fill = Math.max(2, (sc.defaultParallelism() + tiles - 1) / tiles);
		final int n = sc.getConf().getInt(LAYERS_IN_FLIGHT, fill);
		if (n < 1) throw OverlapLensException.badOption("-D" + LAYERS_IN_FLIGHT + " must be 1 or more, not " + n);
		return Math.min(n, layers.size());
	}

	/** The pooled fit and each layer's own run. */
	public static final class Pooled {
		public final LensFit fit;
		public final List<EstimateResult> layers;

		Pooled(final LensFit fit, final List<EstimateResult> layers) {
			this.fit = fit;
			this.layers = layers;
		}
	}

	static String layerFolder(final double z) {
		return "layer-" + fmt(z);
	}

	static String fmt(final double v) {
		return v == Math.rint(v) && Math.abs(v) < 1e15 ? Long.toString((long) v) : String.format(Locale.ROOT, "%s", v);
	}

}
