package org.overlaplens.spark;

import java.io.File;
import java.net.URISyntaxException;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Locale;

import org.apache.spark.SparkConf;
import org.apache.spark.SparkEnv;
import org.apache.spark.api.java.JavaSparkContext;
import org.overlaplens.OverlapLensException;

/**
 * What the job needs of a cluster and tells about it: it ships its own jar to the executors (java -jar does not,
 * spark-submit does), waits a bounded time for the first executor instead of Spark's endless "Initial job has
 * not accepted any resources", points a failed driver at the workers' logs, and says for run.json which
 * executors with how many cores did the work. A master of "local" or "local[N]" has no executors of its own
 * and needs none of this; "local-cluster[...]" (executors as child JVMs) is a cluster.
 */
final class SparkCluster {

	/** How long the driver waits for the first executor, seconds (a -Dspark.* setting, like Spark's own). */
	static final String EXECUTOR_TIMEOUT = "spark.overlaplens.executorTimeout";
	static final int DEFAULT_EXECUTOR_TIMEOUT = 120;

	private SparkCluster() {}

	/** True for Spark's in-process masters (local, local[N], local[*], local[N,F]). */
	static boolean inProcess(final String master) {
		return master.equals("local") || master.startsWith("local[");
	}

	/**
	 * On a cluster, the executors get this job's classes: the jar it runs from goes into spark.jars (added to
	 * what the user gave); run from a classes folder (tests, an IDE: same machine) that folder goes onto the
	 * executors' class path instead.
	 */
	static void shipThisJob(final SparkConf conf) {
		if (inProcess(conf.get("spark.master"))) return;
		final File self = codeSource();
		if (self == null) return;
		if (self.isFile()) {
			final String jars = conf.get("spark.jars", "");
			final List<String> all = new ArrayList<>();
			for (final String j : jars.split(",")) if (!j.trim().isEmpty()) all.add(j.trim());
			if (!all.contains(self.getPath()) && !all.contains(self.toURI().toString())) all.add(self.getPath());
			conf.set("spark.jars", String.join(",", all));
		}
		else {
			final String cp = conf.get("spark.executor.extraClassPath", "");
			conf.set("spark.executor.extraClassPath", cp.isEmpty() ? self.getPath() : cp + File.pathSeparator + self
				.getPath());
		}
	}

	private static File codeSource() {
		try {
			return new File(SparkCluster.class.getProtectionDomain().getCodeSource().getLocation().toURI());
		}
		catch (final URISyntaxException | SecurityException | NullPointerException e) {
			return null;
		}
	}

	/**
	 * On a cluster, a task that failed on an executor is retried on another one (Spark's default may retry it
	 * on the executor where it failed, up to spark.task.maxFailures = 4 times: useless when that executor's host
	 * lacks the image). Unless the user set Spark's own exclusion settings: an executor is excluded for a task after one
	 * failure of it, and for the whole run after two failed tasks (Spark's defaults once enabled); excluded
	 * executors are not killed. {@link ImageSeenNowhere} ends the job when the image is missing everywhere.
	 */
	static void retryElsewhere(final SparkConf conf) {
		if (inProcess(conf.get("spark.master"))) return;
		if (conf.contains("spark.excludeOnFailure.enabled") || conf.contains("spark.blacklist.enabled")) return;
		conf.set("spark.excludeOnFailure.enabled", "true");
		conf.setIfMissing("spark.excludeOnFailure.task.maxTaskAttemptsPerExecutor", "1");
	}

	/**
	 * Waits until at least one executor has registered; a cluster that never gives one (no free worker with the
	 * asked memory and cores, or executors that die at start) fails after the timeout with what to check.
	 */
	static void awaitExecutors(final JavaSparkContext sc) {
		if (inProcess(sc.master())) return;
		final int timeout = sc.getConf().getInt(EXECUTOR_TIMEOUT, DEFAULT_EXECUTOR_TIMEOUT);
		final long until = System.nanoTime() + timeout * 1_000_000_000L;
		while (sc.sc().statusTracker().getExecutorInfos().length < 2) { // the driver is listed too
			if (sc.sc().isStopped()) throw new OverlapLensException("the cluster ended the application before any " +
				"executor started (the master removes an application whose executors keep failing)" + logsHint(sc));
			if (System.nanoTime() > until) throw new OverlapLensException(String.format(Locale.ROOT,
				"no executor accepted the application in %d s (%s): check that a worker has %s memory and a free " +
					"core for it (-Dspark.executor.memory, -Dspark.cores.max) and that its executors start%s", timeout,
				EXECUTOR_TIMEOUT, sc.getConf().get("spark.executor.memory", "1g"), logsHint(sc)));
			try {
				Thread.sleep(200);
			}
			catch (final InterruptedException e) {
				Thread.currentThread().interrupt();
				throw new OverlapLensException("interrupted while waiting for the cluster's executors");
			}
		}
	}

	/** Where a cluster's executors left their output: the place to look when the driver only sees a failure. */
	static String logsHint(final JavaSparkContext sc) {
		if (inProcess(sc.master())) return "";
		return "; see the executors' logs on the workers: WORKER_DIR/" + sc.sc().applicationId() +
			"/EXECUTOR_ID/stderr (WORKER_DIR is the worker's --work-dir, by default SPARK_HOME/work)";
	}

	/** The driver's message for a failed job, with the executors' losses it saw and the hint to their logs. */
	static String explain(final String message, final JavaSparkContext sc) {
		if (sc == null || inProcess(sc.master())) return message;
		final ExecutorLog log = ExecutorLog.current();
		final String lost = log == null ? "" : log.lost();
		return message + (lost.isEmpty() ? "" : "; executors lost: " + lost) + logsHint(sc);
	}

	/** The executor running this code and its host, for an executor's error message. */
	static String thisExecutor() {
		final SparkEnv env = SparkEnv.get();
		if (env == null) return "on this machine";
		return "executor " + env.executorId() + " on host " + env.blockManager().blockManagerId().host();
	}

	/** run.json's "backend": the master and the executors that worked, their cores and memory. */
	static Map<String, Object> describe(final JavaSparkContext sc) {
		final Map<String, Object> m = new LinkedHashMap<>();
		m.put("spark_master", sc.master());
		m.put("default_parallelism", sc.defaultParallelism());
		m.put("task_cpus", sc.getConf().getInt("spark.task.cpus", 1));
		if (inProcess(sc.master())) {
			m.put("executor_cores", sc.defaultParallelism());
			return m;
		}
		m.put("executor_memory", sc.getConf().get("spark.executor.memory", "1g"));
		final ExecutorLog log = ExecutorLog.current();
		if (log != null) log.describe(m);
		return m;
	}
}
