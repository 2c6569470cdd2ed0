package org.overlaplens.spark;

import java.util.HashMap;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;

import org.apache.spark.ExceptionFailure;
import org.apache.spark.SparkContext;
import org.apache.spark.scheduler.SparkListener;
import org.apache.spark.scheduler.SparkListenerTaskEnd;
import org.overlaplens.OverlapLensException;

/**
 * Ends a job whose tile image no executor can see: once a task has failed with "no such image file" ({@link
 * TileTask#NOT_SEEN}) on every executor alive, its stage is cancelled and the job fails with that message,
 * instead of Spark trying on (after {@link SparkCluster#retryElsewhere} each retry goes to another executor;
 * with all of them excluded Spark would kill an idle one and wait for a new one for minutes). An image missing
 * on some executors only (a mount missing on one host) still gets its retry elsewhere. Added by {@link
 * SparkMain} on a cluster; one SparkContext per JVM, so the latest one is the current one.
 */
final class ImageSeenNowhere extends SparkListener {

	private static volatile ImageSeenNowhere current;

	private final SparkContext sc;
	/** stage, attempt and task index -> the executors where it failed for want of its image. */
	private final Map<String, Set<String>> failedOn = new HashMap<>();
	private volatile String message;

	private ImageSeenNowhere(final SparkContext sc) {
		this.sc = sc;
	}

	/** Watches the context's tasks from now on. */
	static void watch(final SparkContext sc) {
		final ImageSeenNowhere w = new ImageSeenNowhere(sc);
		sc.addSparkListener(w);
		current = w;
	}

	/** The message a job of {@code sc} was ended with (the last executor's), or null when none was. */
	static String endedWith(final SparkContext sc) {
		final ImageSeenNowhere w = current;
		return w == null || w.sc != sc ? null : w.message;
	}

	@Override
	public void onTaskEnd(final SparkListenerTaskEnd e) {
		if (!(e.reason() instanceof ExceptionFailure)) return;
		final ExceptionFailure f = (ExceptionFailure) e.reason();
		if (!f.className().equals(OverlapLensException.class.getName()) || f.description() == null || !f
			.description().contains(TileTask.NOT_SEEN)) return;
		final ExecutorLog log = ExecutorLog.current();
		if (log == null) return;
		final Set<String> tried;
		synchronized (this) {
			tried = failedOn.computeIfAbsent(e.stageId() + "." + e.stageAttemptId() + "." + e.taskInfo().index(),
				k -> new TreeSet<>());
			tried.add(e.taskInfo().executorId());
			if (!tried.containsAll(log.aliveExecutors())) return;
			if (message != null) return;
			message = f.description() + "; it failed the same way on every executor (" + String.join(", ", tried) + ")";
		}
		sc.cancelStage(e.stageId(), message);
	}
}
