package org.overlaplens.spark;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.Locale;

import org.overlaplens.pipeline.EstimateOptions;
import org.overlaplens.pipeline.AllLayersEstimate;
import org.overlaplens.pipeline.Progress;

/**
 * scripts/bench-spark.sh's timer: estimate --all-layers of PROJECT into OUT on one machine (the single-machine
 * pipeline per layer, one layer after another, in this JVM) or as the Spark job on MASTER; prints the wall
 * time, Spark's start-up included. Usage: SparkBenchmark one|MASTER PROJECT OUT LAYERS
 */
final class SparkBenchmark {

	private SparkBenchmark() {}

	public static void main(final String[] args) {
		final String mode = args[0];
		final Path project = Paths.get(args[1]), out = Paths.get(args[2]);
		final int layers = Integer.parseInt(args[3]);
		final long t0 = System.nanoTime();
		if (mode.equals("one")) {
			final EstimateOptions o = new EstimateOptions();
			o.project = project;
			o.outDir = out;
			o.threads = Runtime.getRuntime().availableProcessors();
			o.allLayers = true;
			new AllLayersEstimate(o, Progress.NONE).run();
		}
		else {
			final PrintWriter err = new PrintWriter(System.err, true);
			final int rc = SparkMain.run(new String[] { "--master", mode, "estimate", project.toString(), "--out", out
				.toString(), "--all-layers" }, new PrintWriter(new java.io.StringWriter(), true), err);
			if (rc != 0) System.exit(rc);
		}
		final double s = (System.nanoTime() - t0) * 1e-9;
		System.out.println(String.format(Locale.ROOT, "%-28s %4d layers  %8.1f s  %6.2f s/layer", mode, layers, s, s /
			layers));
		System.exit(0);
	}
}
