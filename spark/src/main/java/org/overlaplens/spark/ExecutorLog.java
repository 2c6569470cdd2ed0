package org.overlaplens.spark;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

import org.apache.spark.SparkConf;
import org.apache.spark.scheduler.SparkListener;
import org.apache.spark.scheduler.SparkListenerExecutorAdded;
import org.apache.spark.scheduler.SparkListenerExecutorRemoved;

/**
 * The executors a run had, as the driver heard of them: host and cores of each (Spark's status tracker does
 * not say cores) and why any was lost. Spark creates it from spark.extraListeners (set by {@link SparkMain})
 * before any executor registers; one SparkContext per JVM, so the latest one is the current one.
 */
public final class ExecutorLog extends SparkListener {

	private static volatile ExecutorLog current;

	private final Map<String, String> hosts = new TreeMap<>();
	private final Map<String, Integer> cores = new TreeMap<>();
	private final Map<String, Integer> alive = new TreeMap<>();
	private final List<String> lost = new ArrayList<>();

	/** The constructor Spark calls for spark.extraListeners. */
	public ExecutorLog(final SparkConf conf) {
		current = this;
	}

	static ExecutorLog current() {
		return current;
	}

	/** Adds this listener to the context the configuration creates. */
	static void register(final SparkConf conf) {
		final String name = ExecutorLog.class.getName();
		final String l = conf.get("spark.extraListeners", "");
		if (!l.contains(name)) conf.set("spark.extraListeners", l.isEmpty() ? name : l + "," + name);
	}

	@Override
	public synchronized void onExecutorAdded(final SparkListenerExecutorAdded e) {
		hosts.put(e.executorId(), e.executorInfo().executorHost());
		cores.put(e.executorId(), e.executorInfo().totalCores());
		alive.put(e.executorId(), e.executorInfo().totalCores());
	}

	@Override
	public synchronized void onExecutorRemoved(final SparkListenerExecutorRemoved e) {
		alive.remove(e.executorId());
		lost.add("executor " + e.executorId() + " on " + hosts.getOrDefault(e.executorId(), "?") + ": " + e.reason());
	}

	/** The executors lost so far and why, on one line ("" when none). */
	synchronized String lost() {
		return String.join("; ", lost);
	}

	/** The ids of the executors alive now. */
	synchronized java.util.Set<String> aliveExecutors() {
		return new java.util.TreeSet<>(alive.keySet());
	}

	/** Cores of the executors alive now. */
	synchronized int aliveCores() {
		int n = 0;
		for (final int c : alive.values()) n += c;
		return n;
	}

	synchronized void describe(final Map<String, Object> m) {
		m.put("executor_cores", aliveCores());
		final List<Object> all = new ArrayList<>();
		for (final Map.Entry<String, String> e : hosts.entrySet()) {
			final Map<String, Object> x = new LinkedHashMap<>();
			x.put("id", e.getKey());
			x.put("host", e.getValue());
			x.put("cores", cores.get(e.getKey()));
			x.put("alive", alive.containsKey(e.getKey()));
			all.add(x);
		}
		m.put("executors", all);
		if (!lost.isEmpty()) m.put("executors_lost", new ArrayList<>(lost));
	}
}
