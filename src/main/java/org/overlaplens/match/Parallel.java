package org.overlaplens.match;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;

/** Splits an index range into fixed blocks for a few threads; each block writes only its own slots. */
final class Parallel {

	interface Block {
		void run(int from, int to);
	}

	private Parallel() {}

	static void forRange(final int n, final int threads, final Block block) {
		if (threads <= 1 || n < 4096) {
			block.run(0, n);
			return;
		}
		final ExecutorService pool = Executors.newFixedThreadPool(threads);
		try {
			final int chunk = (n + threads * 4 - 1) / (threads * 4);
			final List<Future<?>> futures = new ArrayList<>();
			for (int from = 0; from < n; from += chunk) {
				final int f = from, t = Math.min(n, from + chunk);
				futures.add(pool.submit(() -> block.run(f, t)));
			}
			for (final Future<?> fu : futures) fu.get();
		}
		catch (final InterruptedException e) {
			Thread.currentThread().interrupt();
			throw new IllegalStateException("interrupted", e);
		}
		catch (final ExecutionException e) {
			final Throwable c = e.getCause();
			if (c instanceof RuntimeException) throw (RuntimeException) c;
			throw new IllegalStateException(c);
		}
		finally {
			pool.shutdownNow();
		}
	}
}
