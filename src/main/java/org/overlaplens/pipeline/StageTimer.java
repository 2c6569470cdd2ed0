package org.overlaplens.pipeline;

import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.util.LinkedHashMap;
import java.util.Map;

/** Wall time per stage and the peak heap, for run.json (kept out of result.json: timings vary). */
final class StageTimer {

	private final Map<String, Double> seconds = new LinkedHashMap<>(), cpu = new LinkedHashMap<>(),
		background = new LinkedHashMap<>();
	/** Where the work ran (a Spark cluster's executors), from the matching backend; empty in this process. */
	private final Map<String, Object> backend = new LinkedHashMap<>();
	private String current;
	private long since, cpuSince;
	private final long start = System.nanoTime(), cpuStart = processCpuNanos();

	/** A stage begins: the last moment to honour a stop request before it (util.Cancellation). */
	void start(final String stage) {
		org.overlaplens.util.Cancellation.check();
		if (current != null) stop();
		current = stage;
		since = System.nanoTime();
		cpuSince = processCpuNanos();
	}

	void stop() {
		if (current == null) return;
		seconds.merge(current, (System.nanoTime() - since) * 1e-9, Double::sum);
		cpu.merge(current, (processCpuNanos() - cpuSince) * 1e-9, Double::sum);
		current = null;
	}

	/** Seconds of work done on a background thread alongside the stages (not part of any stage's wall time). */
	void background(final String what, final double secs) {
		background.put(what, secs);
	}

	/**
	 * CPU time of the whole JVM (all threads, JIT and GC included): on a machine shared with other jobs, a
	 * fairer measure of the work than wall time; -1 where the JVM does not say.
	 */
	static long processCpuNanos() {
		final java.lang.management.OperatingSystemMXBean os = ManagementFactory.getOperatingSystemMXBean();
		if (os instanceof com.sun.management.OperatingSystemMXBean)
			return ((com.sun.management.OperatingSystemMXBean) os).getProcessCpuTime();
		return -1;
	}

	void backend(final Map<String, Object> info) {
		backend.putAll(info);
	}

	Map<String, Double> seconds() {
		return seconds;
	}

	Map<String, Object> toJson(final int threads) {
		final Map<String, Object> m = new LinkedHashMap<>();
		m.put("threads", threads);
		m.put("java", System.getProperty("java.version"));
		m.put("total_seconds", (System.nanoTime() - start) * 1e-9);
		m.put("stage_seconds", new LinkedHashMap<>(seconds));
		m.put("cpu_seconds", (processCpuNanos() - cpuStart) * 1e-9);
		m.put("stage_cpu_seconds", new LinkedHashMap<>(cpu));
		m.put("background_seconds", new LinkedHashMap<>(background));
		m.put("peak_heap_mb", peakHeapBytes() / 1048576.0);
		m.put("max_heap_mb", Runtime.getRuntime().maxMemory() / 1048576.0);
		if (!backend.isEmpty()) m.put("backend", new LinkedHashMap<>(backend));
		return m;
	}

	/** Sum of the heap pools' peaks (an upper bound of the peak heap in use). */
	static long peakHeapBytes() {
		long peak = 0;
		for (final MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans())
			if (pool.getType() == MemoryType.HEAP && pool.getPeakUsage() != null) peak += pool.getPeakUsage().getUsed();
		return peak;
	}
}
