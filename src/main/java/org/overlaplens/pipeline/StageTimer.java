package org.overlaplens.pipeline;

import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.util.LinkedHashMap;
import java.util.Map;

/** Wall time per stage and the peak heap, for run.json (kept out of result.json: timings vary). */
final class StageTimer {

	private final Map<String, Double> seconds = new LinkedHashMap<>();
	private String current;
	private long since;
	private final long start = System.nanoTime();

	void start(final String stage) {
		if (current != null) stop();
		current = stage;
		since = System.nanoTime();
	}

	void stop() {
		if (current == null) return;
		seconds.merge(current, (System.nanoTime() - since) * 1e-9, Double::sum);
		current = null;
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
		m.put("peak_heap_mb", peakHeapBytes() / 1048576.0);
		m.put("max_heap_mb", Runtime.getRuntime().maxMemory() / 1048576.0);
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
