package org.overlaplens.pipeline;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.overlaplens.OverlapLensException;
import org.overlaplens.fit.LensFit;
import org.overlaplens.match.PointMatch;
import org.overlaplens.trakem2.TrakEM2Layer;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.util.NumberText;
import org.overlaplens.util.Parallel;

/**
 * {@code estimate --all-layers}: every layer with two or more patches of the input (a TrakEM2 project, or render
 * tile specs with one layer per z; {@link MontageInput}) estimated on its own into DIR/layer-Z/ (the outputs of
 * estimate --layer Z), then one model pooled over the layers (one camera) into DIR: their matches with tile ids
 * made unique per layer ("Z/oid") fitted together, each layer's gauge fixed by its own fixed tile
 * ({@link PooledFit}, which leaves differing layers out). The features and matches of each layer come from the
 * {@link MatchingBackend} (null: this process; the Spark job's on a cluster); {@code layersAtOnce} says how many
 * layers run at once. Layers are pooled in layer order, so the answer does not depend on which finished first.
 */
public final class AllLayersEstimate {

	/** What --all-layers writes into DIR itself (each layer's files go to its own layer folder). */
	static final List<String> POOLED_OUTPUTS = Arrays.asList("result.json", "matches.csv", "error.txt",
		PooledFit.LENS_BY_LAYER_CSV, PooledFit.LENS_BY_LAYER_PNG);

	/** How many layers run at once, given how many there are and the most patches of one. */
	public interface LayersAtOnce {
		int of(int layers, int mostPatches);
	}

	/** One layer after the other, each with all the run's threads (estimate on one machine). */
	public static final LayersAtOnce ONE_AT_A_TIME = (layers, mostPatches) -> 1;

	private final EstimateOptions o;
	private final Progress progress;
	private final MatchingBackend backend;
	private final LayersAtOnce layersAtOnce;

	/** On this machine, one layer at a time. */
	public AllLayersEstimate(final EstimateOptions options, final Progress progress) {
		this(options, progress, null, ONE_AT_A_TIME);
	}

	/** @param backend where the features and matches are computed (null: in this process) */
	public AllLayersEstimate(final EstimateOptions options, final Progress progress, final MatchingBackend backend,
		final LayersAtOnce layersAtOnce)
	{
		this.o = options;
		this.progress = progress;
		this.backend = backend;
		this.layersAtOnce = layersAtOnce;
	}

	/** The folder of layer z's own outputs in DIR (also where apply --per-layer looks for them). */
	public static String layerFolder(final double z) {
		return "layer-" + NumberText.integerOrShortest(z);
	}

	/** The pooled fit and each layer's own run, in layer order. */
	public static final class Result {
		public final LensFit pooled;
		public final List<EstimateResult> layers;
		/** DIR/result.json, the pooled model. */
		public final java.nio.file.Path resultFile;

		Result(final LensFit pooled, final List<EstimateResult> layers, final java.nio.file.Path resultFile) {
			this.pooled = pooled;
			this.layers = layers;
			this.resultFile = resultFile;
		}

		/**
		 * The console's lines of the pooled model's verdict as DIR/result.json says it (where the layers all differ
		 * it is {@value PooledLayers#PER_LAYER}, not the fit's own).
		 */
		public String verdictSummary() {
			final Object root = org.overlaplens.util.Json.read(resultFile);
			final Object v = root instanceof Map ? ((Map<?, ?>) root).get("verdict") : null;
			if (!(v instanceof Map)) return "verdict: none in " + resultFile;
			final Map<?, ?> m = (Map<?, ?>) v;
			final List<String> reasons = new ArrayList<>();
			if (m.get("reasons") instanceof List) for (final Object x : (List<?>) m.get("reasons")) reasons.add(String
				.valueOf(x));
			return "verdict: " + m.get("decision") + " (" + String.join("; ", reasons) + ")\n  next step: " + m.get(
				"next_step");
		}
	}

	/** A layer's run: what it wrote and what it found (the pool's data: its matches and fit). */
	private static final class LayerRun {
		final EstimateResult result;
		final LayerEstimate estimate;

		LayerRun(final EstimateResult result, final LayerEstimate estimate) {
			this.result = result;
			this.estimate = estimate;
		}
	}

	public Result run() {
		if (o.project == null || o.outDir == null) throw new OverlapLensException("estimate needs a project and --out");
		if (!o.allLayers) throw new IllegalArgumentException("AllLayersEstimate without allLayers");
		o.validate();
		// as estimate: never replace the project; the earlier pooled outputs are replaced only by a run that succeeds
		return EstimatePipeline.intoFolder(o, progress, "estimate --all-layers", POOLED_OUTPUTS, this::pool);
	}


	private Result pool(final OutputFolder folder) {
		final List<TrakEM2Layer> layers = new ArrayList<>();
		int mostPatches = 1;
		for (final TrakEM2Layer l : MontageInput.read(o.project).project.layers())
			if (l.patches().size() >= 2) {
				layers.add(l);
				mostPatches = Math.max(mostPatches, l.patches().size());
			}
		if (layers.isEmpty()) throw OverlapLensException.inFile(o.project,
			"no layer has two or more patches, so there are no overlaps to measure");
		folder.removeEarlierOutputs();
		final List<EstimateOptions> options = new ArrayList<>();
		for (final TrakEM2Layer l : layers) {
			final EstimateOptions lo = o.copy();
			lo.allLayers = false;
			lo.layer = l.z;
			lo.outDir = o.outDir.resolve(layerFolder(l.z));
			options.add(lo);
		}
		final int inFlight = Math.min(layers.size(), layersAtOnce.of(layers.size(), mostPatches));
		if (inFlight < 1) throw new IllegalArgumentException("layers at once: " + inFlight);
		if (inFlight > 1) progress.stage("layers", layers.size() + " layers, " + inFlight + " at a time");
		// each layer is its own pipeline writing its own folder
		final List<LayerRun> done = new ArrayList<>();
		// (closing the pool waits for the layers still running: none goes on once the failure is reported)
		try (Parallel parallel = new Parallel(inFlight)) {
			try {
				parallel.inOrder(layers.size(), i -> {
					progress.stage("layer", "z=" + NumberText.integerOrShortest(layers.get(i).z) + " -> " + options.get(i)
						.outDir);
					final EstimatePipeline p = new EstimatePipeline(options.get(i), progress, backend);
					final EstimateResult r = p.run();
					return new LayerRun(r, p.layerEstimate());
				}, (i, p) -> done.add(p));
			}
			catch (final RuntimeException | Error e) {
				// a failed layer ends the others' work at the backend, so they end (one line, not a trace each)
				if (backend != null) backend.cancelAll();
				throw e;
			}
		}
		final List<EstimateResult> results = new ArrayList<>();
		final List<Object> summary = new ArrayList<>();
		final List<PointMatch> pooled = new ArrayList<>();
		final Map<String, int[]> sizes = new LinkedHashMap<>();
		final Map<String, double[]> initial = new LinkedHashMap<>();
		final List<String> fixed = new ArrayList<>();
		final List<Double> zs = new ArrayList<>();
		final List<LensFit> layerFits = new ArrayList<>();
		for (int i = 0; i < layers.size(); i++) {
			final TrakEM2Layer l = layers.get(i);
			final EstimateResult r = done.get(i).result;
			final LayerEstimate e = done.get(i).estimate;
			results.add(r);
			final Map<String, Object> s = new LinkedHashMap<>();
			s.put("z", l.z);
			s.put("folder", layerFolder(l.z));
			s.put("model", r.resultJson().get("model"));
			summary.add(s);
			// the layer's matches as its matches.csv holds them (CsvWriter's doubles round-trip exactly)
			final String p = NumberText.integerOrShortest(l.z) + "/";
			for (final PointMatch m : e.matches) pooled.add(new PointMatch(p + m.tileA, m.xa, m.ya, p + m.tileB, m.xb,
				m.yb));
			// the layer's own fit places its tiles: the pooled fit starts there, the layer's fixed tile stays
			for (final TrakEM2Patch t : l.patches()) sizes.put(p + t.oid, new int[] { t.oWidth, t.oHeight });
			for (final Map.Entry<String, double[]> en : e.fit.offsets.entrySet()) initial.put(p + en.getKey(), en
				.getValue());
			fixed.add(p + e.fit.fixedTile);
			zs.add(l.z);
			layerFits.add(e.fit);
		}
		final Map<String, Object> extra = new LinkedHashMap<>();
		extra.put("layers", summary);
		progress.stage("pooled", "one model over " + layers.size() + " layers, " + pooled.size() + " matches");
		// also DIR/lens_by_layer.csv and .png: each layer's model against the others'
		final LensFit fit = PooledFit.run(pooled, sizes, initial, fixed.get(0), fixed.subList(1, fixed.size()), o,
			folder, extra, zs, layerFits).pooled;
		progress.stage("pooled", fit.model.type() + " " + Arrays.toString(fit.model.reportNames()) + " = " + Arrays
			.toString(fit.modelValues) + " -> " + o.outDir.resolve("result.json"));
		return new Result(fit, results, o.outDir.resolve("result.json"));
	}
}
