package org.overlaplens.util;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.FutureTask;
import java.util.function.IntFunction;

/**
 * The one thread pool outside the fit: splits index ranges over a fixed number of threads (SIFT's scale space
 * and keypoints, the window matcher) and streams ordered results (the synthesizer's tile strips).
 * Work is cut into the same chunks whatever the thread count and results come back in chunk order, so
 * output never depends on scheduling.
 */
public final class Parallel implements AutoCloseable {

	public interface RangeTask<T> {
		T run(int from, int to);
	}

	public interface RangeAction {
		void run(int from, int to);
	}

	private final int threads;
	private final ExecutorService pool;

	public Parallel(final int threads) {
		this.threads = Math.max(1, threads);
		this.pool = this.threads == 1 ? null : Executors.newFixedThreadPool(this.threads, r -> {
			final Thread t = new Thread(r, "overlaplens-worker");
			t.setDaemon(true);
			return t;
		});
	}

	public int threads() {
		return threads;
	}

	/** Runs task over [0, n) in chunks of at least minChunk; returns the chunks' results in order. */
	public <T> List<T> map(final int n, final int minChunk, final RangeTask<T> task) {
		if (n <= 0) return new ArrayList<>();
		return mapChunks(n, (int) Math.max(1, Math.min(4L * threads, n / Math.max(1, minChunk))), task);
	}

	/**
	 * Runs task over [0, n) cut into exactly {@code chunks} ranges, whatever the thread count (for sums whose
	 * bits must not depend on it: the caller adds the results in order); returns the chunks' results in order.
	 */
	public <T> List<T> mapChunks(final int n, final int chunks, final RangeTask<T> task) {
		final List<T> out = new ArrayList<>();
		if (n <= 0) return out;
		if (pool == null || chunks == 1) {
			for (int c = 0; c < chunks; c++) {
				Cancellation.check();
				out.add(task.run(start(c, chunks, n), start(c + 1, chunks, n)));
			}
			return out;
		}
		final List<Future<T>> futures = new ArrayList<>(chunks);
		for (int c = 0; c < chunks; c++) {
			final int from = start(c, chunks, n), to = start(c + 1, chunks, n);
			futures.add(pool.submit(Cancellation.carried(() -> task.run(from, to))));
		}
		for (final Future<T> f : futures)
			out.add(join(f));
		return out;
	}

	public void forEach(final int n, final int minChunk, final RangeAction action) {
		map(n, minChunk, (from, to) -> {
			action.run(from, to);
			return null;
		});
	}

	/** Receives the results of {@link #inOrder} one by one. */
	public interface OrderedSink<T, E extends Exception> {
		void accept(int index, T result) throws E;
	}

	/**
	 * Computes task(0), ..., task(n-1) on the pool and hands each result to {@code sink} in index order on the
	 * calling thread, with at most 2 x threads results computed ahead: a stream of large pieces (a tile's
	 * strips) never has to be held whole. One thread computes each in turn in the caller.
	 */
	public <T, E extends Exception> void inOrder(final int n, final IntFunction<T> task, final OrderedSink<T, E> sink)
		throws E
	{
		if (pool == null) {
			for (int i = 0; i < n; i++) {
				Cancellation.check();
				sink.accept(i, task.apply(i));
			}
			return;
		}
		final ArrayDeque<Future<T>> pending = new ArrayDeque<>();
		int next = 0;
		try {
			for (int i = 0; i < n; i++) {
				while (next < n && pending.size() < 2 * threads) {
					final int k = next++;
					pending.add(pool.submit(Cancellation.carried(() -> task.apply(k))));
				}
				sink.accept(i, join(pending.poll()));
			}
		}
		finally {
			// a failed sink or task: what is still queued is of no use
			for (final Future<T> f : pending) f.cancel(true);
		}
	}

	/**
	 * The result of a task on a pool: its own RuntimeException or Error rethrown as it is (not wrapped in an
	 * ExecutionException), so a worker's one-line OverlapLensException reaches the user unchanged.
	 */
	public static <T> T join(final Future<T> f) {
		try {
			return f.get();
		}
		catch (final InterruptedException e) {
			Thread.currentThread().interrupt();
			throw new IllegalStateException("interrupted", e);
		}
		catch (final ExecutionException e) {
			final Throwable c = e.getCause();
			if (c instanceof RuntimeException) throw (RuntimeException) c;
			if (c instanceof Error) throw (Error) c;
			throw new IllegalStateException(c);
		}
	}

	/**
	 * Runs one task on a pool thread while the caller goes on (with one thread: now, on the caller's), e.g.
	 * hashing the inputs while SIFT runs; its result or error comes from the future.
	 */
	public <T> Future<T> background(final Callable<T> task) {
		if (pool != null) return pool.submit(Cancellation.carried(task));
		final FutureTask<T> now = new FutureTask<>(task);
		now.run();
		return now;
	}

	private static int start(final int c, final int chunks, final int n) {
		return (int) ((long) c * n / chunks);
	}

	/**
	 * Interrupts what still runs and waits (up to {@link #DRAIN_SECONDS}) until it has ended: after a failure the
	 * caller goes on (and stops a Spark context, deletes staged outputs) only once no task of this pool is left
	 * working on it; a task still running then would fail against a stopped context and print its own trace
	 * (issue 27: 17 RejectedExecutionException traces before the one-line reason).
	 */
	@Override
	public void close() {
		if (pool == null) return;
		pool.shutdownNow();
		try {
			pool.awaitTermination(DRAIN_SECONDS, java.util.concurrent.TimeUnit.SECONDS);
		}
		catch (final InterruptedException e) {
			Thread.currentThread().interrupt();
		}
	}

	/** How long {@link #close} waits for interrupted tasks to end. */
	static final int DRAIN_SECONDS = 60;

	/** Whether every task of this pool has ended (after {@link #close}). */
	boolean drained() {
		return pool == null || pool.isTerminated();
	}
}
