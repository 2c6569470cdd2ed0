package org.overlaplens.spark;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.apache.spark.api.java.JavaSparkContext;
import org.overlaplens.OverlapLensException;
import org.overlaplens.io.AtomicFiles;
import org.overlaplens.io.Json;
import org.overlaplens.match.MatchesCsv;
import org.overlaplens.match.PointMatch;
import org.overlaplens.pipeline.EstimateOptions;
import org.overlaplens.pipeline.EstimatePipeline;
import org.overlaplens.pipeline.EstimateResult;
import org.overlaplens.pipeline.Progress;
import org.overlaplens.trakem2.TrakEM2Layer;
import org.overlaplens.trakem2.TrakEM2ProjectReader;

/**
 * estimate on Spark: the single-machine {@link EstimatePipeline} with {@link SparkMatching} as its backend,
 * so the driver solves the offsets, runs the fit with the same estimator code and writes the same outputs.
 * With all layers, each layer with two or more patches is estimated on its own into DIR/layer-Z/.
 */
public final class SparkEstimate {

	private SparkEstimate() {}

	/** One layer (the one the options name, or the first with two or more patches), outputs in DIR. */
	public static EstimateResult run(final JavaSparkContext sc, final EstimateOptions o, final Progress progress) {
		return new EstimatePipeline(o, progress, new SparkMatching(sc)).run();
	}

	/** Every layer with two or more patches into DIR/layer-Z/; DIR/layers.json lists them with their models. */
	public static List<EstimateResult> runAllLayers(final JavaSparkContext sc, final EstimateOptions o,
		final Progress progress)
	{
		if (o.layer != null) throw new OverlapLensException("--all-layers and --layer exclude each other");
		if (o.tiles != null) throw new OverlapLensException("--all-layers uses all patches of each layer; drop --tiles");
		final List<TrakEM2Layer> layers = new ArrayList<>();
		for (final TrakEM2Layer l : TrakEM2ProjectReader.read(o.project).layers())
			if (l.patches().size() >= 2) layers.add(l);
		if (layers.isEmpty()) throw OverlapLensException.inFile(o.project,
			"no layer has two or more patches, so there are no overlaps to measure");
		final List<EstimateResult> results = new ArrayList<>();
		final List<Object> summary = new ArrayList<>();
		final List<PointMatch> pooled = new ArrayList<>();
		for (final TrakEM2Layer l : layers) {
			final EstimateOptions lo = copy(o);
			lo.layer = l.z;
			lo.outDir = o.outDir.resolve(layerFolder(l.z));
			progress.stage("layer", "z=" + fmt(l.z) + " -> " + lo.outDir);
			final EstimateResult r = run(sc, lo, progress);
			results.add(r);
			final Map<String, Object> s = new LinkedHashMap<>();
			s.put("z", l.z);
			s.put("folder", layerFolder(l.z));
			s.put("model", r.resultJson().get("model"));
			summary.add(s);
			// the layers' matches with tile ids made unique over layers ("z/oid")
			for (final PointMatch m : MatchesCsv.read(lo.outDir.resolve("matches.csv")))
				pooled.add(new PointMatch(fmt(l.z) + "/" + m.tileA, m.xa, m.ya, fmt(l.z) + "/" + m.tileB, m.xb, m.yb));
		}
		MatchesCsv.write(o.outDir.resolve("matches.csv"), pooled);
		final Map<String, Object> root = new LinkedHashMap<>();
		root.put("project", o.project.getFileName().toString());
		root.put("layers", summary);
		AtomicFiles.writeString(o.outDir.resolve("layers.json"), Json.write(root));
		return results;
	}

	static String layerFolder(final double z) {
		return "layer-" + fmt(z);
	}

	static String fmt(final double v) {
		return v == Math.rint(v) && Math.abs(v) < 1e15 ? Long.toString((long) v) : String.format(Locale.ROOT, "%s", v);
	}

	private static EstimateOptions copy(final EstimateOptions o) {
		final EstimateOptions c = new EstimateOptions();
		c.project = o.project;
		c.outDir = o.outDir;
		c.tiles = o.tiles;
		c.layer = o.layer;
		c.norm = o.norm;
		c.window = o.window;
		c.analysisWindow = o.analysisWindow;
		c.offsetTolerance = o.offsetTolerance;
		c.model = o.model;
		c.objective = o.objective;
		c.regularizer = o.regularizer;
		c.lambda = o.lambda;
		c.tileModel = o.tileModel;
		c.degree = o.degree;
		c.folds = o.folds;
		c.seed = o.seed;
		c.sweepDx = o.sweepDx;
		c.sweepDy = o.sweepDy;
		c.threads = o.threads;
		c.commandLine = new ArrayList<>(o.commandLine);
		return c;
	}

}
