package org.overlaplens.util;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;

/**
 * Splits index ranges over a fixed number of threads (SIFT's scale space and keypoints, the window matcher).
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
			for (int c = 0; c < chunks; c++)
				out.add(task.run(start(c, chunks, n), start(c + 1, chunks, n)));
			return out;
		}
		final List<Future<T>> futures = new ArrayList<>(chunks);
		for (int c = 0; c < chunks; c++) {
			final int from = start(c, chunks, n), to = start(c + 1, chunks, n);
			futures.add(pool.submit(() -> task.run(from, to)));
		}
		try {
			for (final Future<T> f : futures)
				out.add(f.get());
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
		return out;
	}

	public void forEach(final int n, final int minChunk, final RangeAction action) {
		map(n, minChunk, (from, to) -> {
			action.run(from, to);
			return null;
		});
	}

	private static int start(final int c, final int chunks, final int n) {
		return (int) ((long) c * n / chunks);
	}

	@Override
	public void close() {
		if (pool != null) pool.shutdownNow();
	}
}
