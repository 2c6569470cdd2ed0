package org.overlaplens.spark;

import org.apache.spark.api.java.JavaSparkContext;
import org.overlaplens.OverlapLensException;
import org.overlaplens.pipeline.AllLayersEstimate;
import org.overlaplens.pipeline.EstimateOptions;
import org.overlaplens.pipeline.EstimatePipeline;
import org.overlaplens.pipeline.EstimateResult;
import org.overlaplens.pipeline.Progress;

/**
 * estimate on Spark: the single-machine pipelines with {@link SparkMatching} as their backend, so the driver
 * solves the offsets, runs the fit with the same estimator code and writes the same outputs: {@link
 * EstimatePipeline} for one layer, {@link AllLayersEstimate} for {@code --all-layers} (each layer into
 * DIR/layer-Z/, one model pooled over them in DIR), with as many layers at once as fill the cluster's cores.
 */
public final class SparkEstimate {

	private SparkEstimate() {}

	/** One layer (the one the options name, or the first with two or more patches), outputs in DIR. */
	public static EstimateResult run(final JavaSparkContext sc, final EstimateOptions o, final Progress progress) {
		return new EstimatePipeline(o, progress, new SparkMatching(sc)).run();
	}

	/**
	 * Every layer with two or more patches ({@link AllLayersEstimate}); independent layers run at once where the
	 * cluster has cores for them ({@link #layersInFlight}); within a layer all tiles and pairs are distributed.
	 */
	public static AllLayersEstimate.Result runAllLayers(final JavaSparkContext sc, final EstimateOptions o,
		final Progress progress)
	{
		return new AllLayersEstimate(o, progress, new SparkMatching(sc), (layers, mostPatches) -> layersInFlight(sc,
			layers, mostPatches)).run();
	}

	/** Setting for how many layers run at once (default: as many as fill the cluster's cores, at least 2). */
	static final String LAYERS_IN_FLIGHT = "spark.overlaplens.layersInFlight";

	/**
	 * Layers run at once: a layer keeps at most one core per tile busy (SIFT, then its pairs) and leaves the
	 * executors idle while the driver fits it, so enough layers to fill the cores, and at least two so one
	 * layer's fit overlaps the next one's features.
	 */
	static int layersInFlight(final JavaSparkContext sc, final int layers, final int mostPatches) {
		final int tiles = Math.max(1, mostPatches);
		final int fill = Math.max(2, (sc.defaultParallelism() + tiles - 1) / tiles);
		final int n = sc.getConf().getInt(LAYERS_IN_FLIGHT, fill);
		if (n < 1) throw OverlapLensException.badOption("-D" + LAYERS_IN_FLIGHT + " must be 1 or more, not " + n);
		return Math.min(n, layers);
	}
}
