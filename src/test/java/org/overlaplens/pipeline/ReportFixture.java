package org.overlaplens.pipeline;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.Arrays;

/**
 * One small estimate run (a 768 px 2x2 synthetic montage with distortion, a 3 x 3 offset sweep) whose
 * report.html the report's tests read; run once per test JVM, under target/report-check/ so that the page
 * and the browser's screenshot can be looked at after the build.
 */
final class ReportFixture {

	static final Path DIR = Paths.get("target", "report-check").toAbsolutePath();

	private static EstimateResult result;

	private ReportFixture() {}

	static synchronized EstimateResult run() {
		if (result != null) return result;
		try {
			deleteTree(DIR);
			final SynthPipeline.Options s = new SynthPipeline.Options();
			s.out = DIR.resolve("montage");
			s.tile = 768;
			s.offsetError = 3;
			s.seed = 3;
			s.threads = 2;
			final SynthPipeline.Result m = SynthPipeline.run(s);
			final EstimateOptions o = new EstimateOptions();
			o.project = m.project;
			o.outDir = DIR.resolve("estimate");
			o.threads = 2;
			o.sweepDx = SweepRange.parse("--sweep-dx", "-4:4:4");
			o.sweepDy = SweepRange.parse("--sweep-dy", "-4:4:4");
			o.commandLine = Arrays.asList("java", "-jar", "overlap-lens.jar", "estimate", m.project.toString(), "--out", o
				.outDir.toString(), "--sweep-dx", "-4:4:4", "--sweep-dy", "-4:4:4");
			result = new EstimatePipeline(o, Progress.NONE).run();
			return result;
		}
		catch (final IOException e) {
			throw new UncheckedIOException(e);
		}
	}

	static String html() {
		try {
			return new String(Files.readAllBytes(run().report()), StandardCharsets.UTF_8);
		}
		catch (final IOException e) {
			throw new UncheckedIOException(e);
		}
	}

	private static void deleteTree(final Path dir) throws IOException {
		if (!Files.exists(dir)) return;
		try (java.util.stream.Stream<Path> s = Files.walk(dir)) {
			for (final Path p : (Iterable<Path>) s.sorted(java.util.Comparator.reverseOrder())::iterator) Files.delete(p);
		}
	}
}
