package org.overlaplens.spark;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicReference;

import org.apache.spark.SparkConf;
import org.apache.spark.scheduler.SparkListener;
import org.apache.spark.scheduler.SparkListenerTaskStart;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.pipeline.AllLayersEstimate;
import org.overlaplens.pipeline.EstimateOptions;
import org.overlaplens.pipeline.EstimatePipeline;
import org.overlaplens.pipeline.Progress;
import org.overlaplens.util.Json;

/**
 * The job on a real cluster: Spark's local-cluster[2,1,1024] (a master and two workers in this JVM, each
 * executor a child JVM launched from SPARK_HOME, which the build makes under target/spark-home) gives one
 * machine's matches.csv and result.json byte for byte, for one layer and for --all-layers (each layer and the
 * pooled model), the latter with an executor killed while it works; run.json says which executors with how
 * many cores did the work. Skipped without SPARK_HOME (an IDE's run; the build sets it).
 */
class SparkClusterTest {

	static final String CLUSTER = "local-cluster[2,1,1024]";

	@TempDir
	static Path dir;

	static Path project;

	@BeforeAll
	static void render() throws Exception {
		final String home = System.getenv("SPARK_HOME");
		if (home != null && Files.isDirectory(Paths.get(home, "jars"))) project = LayeredProject.make(dir, 512);
	}

	static void assumeSparkHome() {
		assumeTrue(project != null,
			"SPARK_HOME with jars/ is not set: local-cluster executors cannot start (mvn test sets it)");
	}

	@Test
	void onlyLocalAndLocalNRunInProcess() {
		for (final String m : new String[] { "local", "local[2]", "local[*]", "local[2,3]" })
			assertTrue(SparkCluster.inProcess(m), m);
		for (final String m : new String[] { CLUSTER, "spark://host:7077", "yarn" })
			assertFalse(SparkCluster.inProcess(m), m);
	}

	@Test
	void theJobShipsItselfToAClusterOnly() throws Exception {
		final String self = Paths.get(SparkCluster.class.getProtectionDomain().getCodeSource().getLocation().toURI())
			.toString();
		final SparkConf local = new SparkConf(false).setMaster("local[2]");
		SparkCluster.shipThisJob(local);
		assertFalse(local.contains("spark.jars") || local.contains("spark.executor.extraClassPath"), local
			.toDebugString());
		final SparkConf cluster = new SparkConf(false).setMaster("spark://host:7077").set("spark.jars", "/x/other.jar");
		SparkCluster.shipThisJob(cluster);
		// from the build's classes folder: onto the executors' class path; from the jar: into spark.jars
		final String shipped = cluster.get("spark.executor.extraClassPath", "") + "," + cluster.get("spark.jars");
		assertTrue(shipped.contains(self), shipped);
		assertTrue(cluster.get("spark.jars").startsWith("/x/other.jar"), "the user's jars stay: " + cluster.get(
			"spark.jars"));
	}

	static int job(final StringWriter err, final String... args) {
		return SparkMain.run(args, new PrintWriter(new StringWriter(), true), new PrintWriter(err, true));
	}

	static EstimateOptions options(final Path out) {
		final EstimateOptions o = new EstimateOptions();
		o.project = project;
		o.outDir = out;
		o.threads = 2;
		return o;
	}

	@Test
	void oneLayerOnTheClusterGivesOneMachinesAnswer() throws Exception {
		assumeSparkHome();
		final StringWriter err = new StringWriter();
		final Path spark = dir.resolve("cluster-one");
		assertEquals(0, job(err, "--master", CLUSTER, "estimate", project.toString(), "--out", spark.toString()), err
			.toString());
		final Path one = dir.resolve("one-machine");
		new EstimatePipeline(options(one), Progress.NONE).run();
		sameBytes(one, spark, "matches.csv");
		sameBytes(one, spark, "result.json");
		final Map<String, Object> backend = backend(spark);
		assertEquals(CLUSTER, backend.get("spark_master"));
		assertEquals(2, ((Number) backend.get("executor_cores")).intValue(), backend.toString());
		assertEquals(2, ((List<?>) backend.get("executors")).size(), backend.toString());
	}

	@Test
	void allLayersSurviveAnExecutorKilledMidRun() throws Exception {
		assumeSparkHome();
		final StringWriter err = new StringWriter();
		final Path spark = dir.resolve("cluster-all");
		KillAnExecutor.killed.set(null);
		System.setProperty("spark.extraListeners", KillAnExecutor.class.getName());
		try {
			assertEquals(0, job(err, "--master", CLUSTER, "estimate", project.toString(), "--out", spark.toString(),
				"--all-layers"), err.toString());
		}
		finally {
			System.clearProperty("spark.extraListeners");
		}
		assertTrue(KillAnExecutor.killed.get() != null, "an executor was killed during the run");
		// one machine, layer by layer, pooled the same way
		final Path one = dir.resolve("one-machine-all");
		final EstimateOptions all = options(one);
		all.allLayers = true;
		new AllLayersEstimate(all, Progress.NONE).run();
		for (final double z : new double[] { 0, 1 }) {
			final String layer = AllLayersEstimate.layerFolder(z);
			sameBytes(one.resolve(layer), spark.resolve(layer), "matches.csv");
			sameBytes(one.resolve(layer), spark.resolve(layer), "result.json");
		}
		sameBytes(one, spark, "matches.csv");
		sameBytes(one, spark, "result.json");
		assertFalse(Files.exists(spark.resolve("error.txt")), "error.txt");
		// the driver heard of the loss: the layers' run.json list it
		boolean recorded = false;
		for (final double z : new double[] { 0, 1 })
			recorded |= backend(spark.resolve(AllLayersEstimate.layerFolder(z))).containsKey("executors_lost");
		assertTrue(recorded, "run.json records the executor lost");
	}

	@Test
	void aClusterWithNoRoomForAnExecutorFailsInTimeSayingWhatToCheck() {
		assumeSparkHome();
		final StringWriter err = new StringWriter();
		// executors of 2 cores on workers of 1: Spark alone would wait for ever ("Initial job has not accepted
		// any resources")
		System.setProperty("spark.executor.cores", "2");
		System.setProperty(SparkCluster.EXECUTOR_TIMEOUT, "5");
		try {
			assertEquals(1, job(err, "--master", CLUSTER, "estimate", project.toString(), "--out", dir.resolve(
				"no-room").toString()));
		}
		finally {
			System.clearProperty("spark.executor.cores");
			System.clearProperty(SparkCluster.EXECUTOR_TIMEOUT);
		}
		final String e = err.toString();
		assertTrue(e.contains("no executor accepted the application in 5 s") && e.contains("/stderr"), e);
		assertEquals(1, e.trim().split("\n").length, "one line: " + e);
	}

	@Test
	void retriesGoToAnotherExecutorUnlessTheUserSaysOtherwise() {
		final SparkConf cluster = new SparkConf(false).setMaster("spark://host:7077");
		SparkCluster.retryElsewhere(cluster);
		assertEquals("true", cluster.get("spark.excludeOnFailure.enabled"));
		assertEquals("1", cluster.get("spark.excludeOnFailure.task.maxTaskAttemptsPerExecutor"));
		final SparkConf theirs = new SparkConf(false).setMaster("spark://host:7077").set(
			"spark.excludeOnFailure.enabled", "false");
		SparkCluster.retryElsewhere(theirs);
		assertEquals("false", theirs.get("spark.excludeOnFailure.enabled"));
		assertFalse(theirs.contains("spark.excludeOnFailure.task.maxTaskAttemptsPerExecutor"));
		final SparkConf local = new SparkConf(false).setMaster("local[2]");
		SparkCluster.retryElsewhere(local);
		assertFalse(local.contains("spark.excludeOnFailure.enabled"));
	}

	@Test
	void anImageMissingEverywhereFailsOnceOnEachExecutorAndThenStops() throws Exception {
		assumeSparkHome();
		// the first patch's image is nowhere: Spark alone retried it 4 times, on whichever executor was free
		final String xml = text(project);
		final Path broken = dir.resolve("missing-image.xml");
		Files.write(broken, xml.replaceFirst("file_path=\"", "file_path=\"gone/").getBytes(StandardCharsets.UTF_8));
		final StringWriter err = new StringWriter();
		CountFailures.failures.clear();
		System.setProperty("spark.extraListeners", CountFailures.class.getName());
		// both executors up before the first task (else the first failure may come while only one is alive)
		System.setProperty("spark.cores.max", "2");
		System.setProperty("spark.scheduler.minRegisteredResourcesRatio", "1");
		final long t0 = System.nanoTime();
		try {
			assertEquals(1, job(err, "--master", CLUSTER, "estimate", broken.toString(), "--out", dir.resolve(
				"missing").toString()));
		}
		finally {
			System.clearProperty("spark.extraListeners");
			System.clearProperty("spark.cores.max");
			System.clearProperty("spark.scheduler.minRegisteredResourcesRatio");
		}
		final double seconds = (System.nanoTime() - t0) * 1e-9;
		final String e = err.toString();
		assertEquals(1, e.trim().split("\n").length, "one line: " + e);
		assertTrue(e.contains("no such image file") && e.contains("every executor must see the project's images") &&
			e.contains("on host") && e.contains("failed the same way on every executor (0, 1)"), e);
		// one failed attempt on each of the two executors, no more
		assertEquals(2, CountFailures.failures.size(), CountFailures.failures.toString());
		assertEquals(2, new java.util.HashSet<>(CountFailures.failures).size(), CountFailures.failures.toString());
		assertTrue(seconds < 90, "ended in " + seconds + " s");
		assertFalse(Files.exists(dir.resolve("missing").resolve("result.json")), "no result.json");
	}

	/** The executors where a task failed, in order (one entry per failed attempt). */
	public static final class CountFailures extends SparkListener {

		static final List<String> failures = new java.util.concurrent.CopyOnWriteArrayList<>();

		public CountFailures(final SparkConf conf) {}

		@Override
		public void onTaskEnd(final org.apache.spark.scheduler.SparkListenerTaskEnd e) {
			if (e.taskInfo().failed()) failures.add(e.taskInfo().executorId());
		}
	}

	/**
	 * Kills one executor's JVM (a child of this one, where local-cluster's workers live) shortly after the
	 * run's first task started: Spark must rerun what was lost on it, and the answer must not change.
	 */
	public static final class KillAnExecutor extends SparkListener {

		static final AtomicReference<String> killed = new AtomicReference<>();
		private final AtomicBoolean armed = new AtomicBoolean(true);

		public KillAnExecutor(final SparkConf conf) {}

		@Override
		public void onTaskStart(final SparkListenerTaskStart e) {
			if (!armed.getAndSet(false)) return;
			final String executor = e.taskInfo().executorId();
			final Thread t = new Thread(() -> {
				try {
					Thread.sleep(300);
				}
				catch (final InterruptedException x) {
					return;
				}
				ProcessHandle.current().descendants().filter(p -> {
					final Optional<String> c = p.info().commandLine();
					return c.isPresent() && c.get().contains("CoarseGrainedExecutorBackend") && c.get().contains(
						"--executor-id " + executor + " ");
				}).findFirst().ifPresent(p -> {
					p.destroyForcibly();
					killed.set(executor);
				});
			}, "kill-an-executor");
			t.setDaemon(true);
			t.start();
		}
	}

	@SuppressWarnings("unchecked")
	private static Map<String, Object> backend(final Path out) throws Exception {
		final Map<String, Object> r = (Map<String, Object>) Json.parse(text(out.resolve("run.json")));
		return (Map<String, Object>) r.get("backend");
	}

	private static void sameBytes(final Path one, final Path spark, final String file) throws Exception {
		assertTrue(Files.exists(spark.resolve(file)), spark.resolve(file) + " exists");
		if (file.equals("matches.csv")) assertTrue(Files.readAllLines(one.resolve(file)).size() > 100, one.resolve(file) +
			" has matches to compare");
		assertEquals(text(one.resolve(file)), text(spark.resolve(file)), spark.resolve(file) + " as one machine's");
	}

	private static String text(final Path p) throws Exception {
		return new String(Files.readAllBytes(p), StandardCharsets.UTF_8);
	}
}
