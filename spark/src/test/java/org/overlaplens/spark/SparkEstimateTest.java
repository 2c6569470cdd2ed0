package org.overlaplens.spark;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.util.Json;
import org.overlaplens.io.MatchesCsv;
import org.overlaplens.match.PointMatch;
import org.overlaplens.pipeline.AllLayersEstimate;
import org.overlaplens.pipeline.EstimateOptions;
import org.overlaplens.pipeline.EstimatePipeline;
import org.overlaplens.pipeline.Progress;
import org.overlaplens.pipeline.SynthPipeline;

/**
 * The Spark job on local[2] gives the single-machine estimate's answer: the same matches.csv and result.json
 * (K to 1e-9 relative, and in fact bit for bit), for one layer and for each layer of a 2-layer project, and
 * the model pooled over both layers recovers the camera's distortion.
 */
class SparkEstimateTest {

	@TempDir
	static Path dir;

	static Path project;

	@BeforeAll
	static void render() throws Exception {
		project = LayeredProject.make(dir, 1024);
	}

	/** The single-machine estimate into DIR/name. */
	static Path local(final String name, final Double layer) {
		final EstimateOptions o = new EstimateOptions();
		o.project = project;
		o.outDir = dir.resolve(name);
		o.layer = layer;
		o.threads = 2;
		new EstimatePipeline(o, Progress.NONE).run();
		return o.outDir;
	}

	static int job(final StringWriter err, final String... args) {
		return SparkMain.run(args, new PrintWriter(new StringWriter(), true), new PrintWriter(err, true));
	}

	@Test
	void oneLayerGivesTheSingleMachineAnswer() throws Exception {
		final StringWriter err = new StringWriter();
		final Path spark = dir.resolve("spark-one");
		assertEquals(0, job(err, "--master", "local[2]", "estimate", project.toString(), "--out", spark.toString()), err
			.toString());
		final Path one = local("local-one", null);
		sameAnswer(one, spark, "first layer");
		for (final String f : new String[] { "corrected.xml", "report.html", "patch_stats.csv", "band_regression.csv",
			"run.json" })
			assertTrue(Files.exists(spark.resolve(f)), f);
	}

	@Test
	void allLayersGiveEachLayersSingleMachineAnswer() throws Exception {
		final StringWriter err = new StringWriter();
		final Path spark = dir.resolve("spark-all");
		assertEquals(0, job(err, "--master", "local[2]", "estimate", project.toString(), "--out", spark.toString(),
			"--all-layers"), err.toString());
		int n = 0;
		for (final double z : new double[] { 0, 1 }) {
			final Path layer = spark.resolve(AllLayersEstimate.layerFolder(z));
			sameAnswer(local("local-" + z, z), layer, "layer z=" + z);
			n += MatchesCsv.read(layer.resolve("matches.csv")).size();
		}
		// the pooled matches: both layers, tile ids unique per layer
		final List<PointMatch> pooled = MatchesCsv.read(spark.resolve("matches.csv"));
		assertEquals(n, pooled.size());
		assertTrue(pooled.get(0).tileA.startsWith("0/"), pooled.get(0).tileA);
		assertTrue(pooled.get(pooled.size() - 1).tileA.startsWith("1/"), pooled.get(pooled.size() - 1).tileA);
		// the pooled model: one camera (both montages have the same truth), better pinned than either layer
		final double kPooled = k(spark), se = seK(spark);
		final double truth = SynthPipeline.defaultK(1024);
		for (final double z : new double[] { 0, 1 })
			assertTrue(se < seK(spark.resolve(AllLayersEstimate.layerFolder(z))), "pooled standard error " + se);
		assertEquals(truth, kPooled, 4 * se, "pooled K within 4 standard errors of the truth");
	}

	@Test
	void badUsageIsRefusedBeforeSparkStarts() {
		final StringWriter err = new StringWriter();
		assertEquals(2, job(err, "--master", "local[2]", "estimate", project.toString()));
		assertTrue(err.toString().contains("--out"), err.toString());
		assertEquals(2, job(new StringWriter(), "fit", "matches.csv"));
		assertEquals(2, job(new StringWriter(), "--executors", "3", "estimate"));
	}

	@Test
	void aBadImageReadOnAnExecutorIsReportedOnOneLine() throws Exception {
		final Path bad = dir.resolve("bad");
		Files.createDirectories(bad);
		try (java.util.stream.Stream<Path> files = Files.list(project.getParent().resolve("m0"))) {
			for (final Path f : (Iterable<Path>) files::iterator)
				if (Files.isRegularFile(f)) Files.copy(f, bad.resolve(f.getFileName().toString()));
		}
		final Path tile = bad.resolve("tile_r0_c1.tif");
		final byte[] head = java.util.Arrays.copyOf(Files.readAllBytes(tile), 4000);
		Files.write(tile, head);
		final StringWriter err = new StringWriter();
		final Path out = dir.resolve("spark-bad");
		assertEquals(1, job(err, "--master", "local[2]", "estimate", bad.resolve(SynthPipeline.PROJECT).toString(),
			"--out", out.toString()));
		final String[] lines = err.toString().trim().split("\n");
		final String last = lines[lines.length - 1];
		assertTrue(last.startsWith("overlap-lens-spark estimate: ") && last.contains("tile_r0_c1.tif") && last.contains(
			"truncated"), err.toString());
		assertTrue(Files.exists(out.resolve("error.txt")), "error.txt");
		assertTrue(!Files.exists(out.resolve("result.json")), "no result.json from a failed run");
	}

	/**
	 * One missing image in one layer of --all-layers (layer 0, so layer 1 is still running beside it on local[2] and
	 * is ended): one line naming the file, and no stack trace in Spark's log (issue 27: 17
	 * RejectedExecutionException traces came before the one-line reason).
	 */
	@Test
	void aMissingImageInOneLayerIsOneLineWithoutTraces() throws Exception {
		final Path broken = dir.resolve("missing-in-layer-0.xml");
		Files.write(broken, text(project).replaceFirst("file_path=\"", "file_path=\"gone/").getBytes(
			StandardCharsets.UTF_8));
		final Path out = dir.resolve("spark-missing");
		final StringWriter err = new StringWriter();
		final StringWriter logged = new StringWriter();
		final org.apache.logging.log4j.core.LoggerContext ctx = (org.apache.logging.log4j.core.LoggerContext)
			org.apache.logging.log4j.LogManager.getContext(false);
		final org.apache.logging.log4j.core.Appender log = org.apache.logging.log4j.core.appender.WriterAppender
			.newBuilder().setName("test-log").setTarget(logged).setLayout(org.apache.logging.log4j.core.layout.PatternLayout
				.newBuilder().withPattern("%p %c{1}: %m%n%ex").build()).build();
		log.start();
		ctx.getConfiguration().getRootLogger().addAppender(log, null, null);
		ctx.updateLoggers();
		final int rc;
		try {
			rc = job(err, "--master", "local[2]", "estimate", broken.toString(), "--out", out.toString(), "--all-layers");
		}
		finally {
			ctx.getConfiguration().getRootLogger().removeAppender("test-log");
			ctx.updateLoggers();
			log.stop();
		}
		assertEquals(1, rc, err.toString());
		final String e = err.toString().trim();
		assertEquals(1, e.split("\n").length, "one line: " + e);
		assertTrue(e.startsWith("overlap-lens-spark estimate: ") && e.contains("gone/m0/") && e.contains(
			"no such image file"), e);
		final String l = logged.toString();
		assertFalse(l.contains("RejectedExecutionException"), l);
		assertFalse(l.contains("\tat "), "no stack trace in Spark's log: " + l);
		assertTrue(text(out.resolve("error.txt")).contains("gone/m0/"), "error.txt names the file");
		assertFalse(Files.exists(out.resolve("result.json")), "no pooled result.json");
	}

	private static void sameAnswer(final Path local, final Path spark, final String what) throws Exception {
		final List<PointMatch> m = MatchesCsv.read(local.resolve("matches.csv"));
		assertTrue(m.size() > 500, what + ": matches " + m.size());
		assertEquals(text(local.resolve("matches.csv")), text(spark.resolve("matches.csv")), what + ": matches.csv");
		final double k1 = k(local), k2 = k(spark);
		assertEquals(k1, k2, 1e-9 * Math.abs(k1), what + ": K");
		assertEquals(text(local.resolve("result.json")), text(spark.resolve("result.json")), what + ": result.json");
	}

	@SuppressWarnings("unchecked")
	private static double k(final Path out) throws Exception {
		final Map<String, Object> r = (Map<String, Object>) Json.parse(text(out.resolve("result.json")));
		return ((Number) ((Map<String, Object>) r.get("model")).get("K")).doubleValue();
	}

	@SuppressWarnings("unchecked")
	private static double seK(final Path out) throws Exception {
		final Map<String, Object> r = (Map<String, Object>) Json.parse(text(out.resolve("result.json")));
		return ((Number) ((Map<String, Object>) ((Map<String, Object>) r.get("model")).get("standard_error")).get("K"))
			.doubleValue();
	}

	private static String text(final Path p) throws Exception {
		return new String(Files.readAllBytes(p), StandardCharsets.UTF_8);
	}
}
