package org.overlaplens.pipeline;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.Locale;

import org.overlaplens.report.EstimateFigures;
import org.overlaplens.synth.MontageTruth;

/**
 * {@code demo}: a small synthetic montage with known distortion (the report's Table 1 geometry scaled to
 * 2048 px tiles, offsets a few px off), then the whole estimate on it, and how close it came to the truth.
 */
public final class DemoPipeline {

	private DemoPipeline() {}

	/** demo's options ({@link DemoOptionSpecs#SET} declares each once). */
	public static final class Options {
		/** The demo's folder: DIR/montage and DIR/estimate. */
		public Path out = Paths.get("overlap-lens-demo");
		public int threads = Runtime.getRuntime().availableProcessors();

		/** Refuses options out of their bounds in one line naming the option. */
		public void validate() {
			if (out == null) throw org.overlaplens.OverlapLensException.badOption("--out is required");
			DemoOptionSpecs.SET.check(this);
		}
	}

	public static EstimateResult run(final Options options, final Progress progress) {
		options.validate();
		final Path dir = options.out;
		final int threads = options.threads;
		final Path montage = dir.resolve("montage"), estimate = dir.resolve("estimate");
		final SynthPipeline.Options s = new SynthPipeline.Options();
		s.out = montage;
		s.offsetError = 3;
		s.threads = threads;
		// DIR/montage is the demo's own: a rerun (or one after a killed run) renders it again
		s.force = Files.isDirectory(montage);
		progress.stage("synth", "rendering a 2x2 montage of 2048 px tiles with known distortion into " + montage);
		final SynthPipeline.Result m = SynthPipeline.run(s, progress);
		progress.stage("synth", m.summary());

		final EstimateOptions o = new EstimateOptions();
		o.project = m.project;
		o.outDir = estimate;
		o.threads = threads;
		o.commandLine = java.util.Arrays.asList("java", "-jar", "overlap-lens.jar", "estimate", m.project.toString(),
			"--out", estimate.toString());
		final EstimateResult r = new EstimatePipeline(o, progress).run();

		final MontageTruth t = m.truth;
		final double[] c = EstimateFigures.centre(r.fit());
		progress.stage("demo", String.format(Locale.ROOT, "truth K = %.4g, centre (%.1f, %.1f); estimated K = %.4g " +
			"(%+.2f%%), centre (%.1f, %.1f)", t.k, t.centerX, t.centerY, r.fit().modelValues[0], 100 * (r.fit().modelValues[
				0] / t.k - 1), c[0], c[1]));
		return r;
	}
}
