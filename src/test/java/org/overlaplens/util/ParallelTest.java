package org.overlaplens.util;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;

import org.junit.jupiter.api.Test;
import org.overlaplens.OverlapLensException;

class ParallelTest {

	@Test
	void mapGivesTheSameChunksForAnyThreadCount() {
		for (final int threads : new int[] { 1, 3 })
			try (Parallel p = new Parallel(threads)) {
				final List<int[]> chunks = p.map(100, 30, (from, to) -> new int[] { from, to });
				assertEquals(3, chunks.size());
				assertEquals(0, chunks.get(0)[0]);
				assertEquals(100, chunks.get(2)[1]);
				for (int i = 1; i < 3; i++) assertEquals(chunks.get(i - 1)[1], chunks.get(i)[0]);
			}
	}

	/** Results arrive in index order on the caller, never more than 2 x threads computed ahead of the sink. */
	@Test
	void inOrderStreamsResultsInOrderWithABoundedLead() throws IOException {
		for (final int threads : new int[] { 1, 2, 4 })
			try (Parallel p = new Parallel(threads)) {
				final AtomicInteger started = new AtomicInteger();
				final List<Integer> got = new ArrayList<>();
				final Thread caller = Thread.currentThread();
				p.inOrder(50, i -> {
					started.incrementAndGet();
					return i * i;
				}, (i, v) -> {
					assertSame(caller, Thread.currentThread());
					assertTrue(started.get() <= i + 1 + 2 * threads, "lead " + (started.get() - i));
					assertEquals(i * i, (int) v);
					got.add(i);
				});
				assertEquals(50, got.size());
				for (int i = 0; i < 50; i++) assertEquals(i, (int) got.get(i));
			}
	}

	@Test
	void aWorkersExceptionReachesTheCallerUnwrapped() {
		try (Parallel p = new Parallel(2)) {
			final OverlapLensException e = assertThrows(OverlapLensException.class, () -> p.inOrder(10, i -> {
				if (i == 3) throw new OverlapLensException("tile 3: bad");
				return i;
			}, (i, v) -> {}));
			assertEquals("tile 3: bad", e.getMessage());
			assertThrows(IOException.class, () -> p.inOrder(10, i -> i, (i, v) -> {
				if (i == 5) throw new IOException("disk full");
			}));
		}
	}

	/**
	 * issue 27: after one task fails, close() returns only once the others have ended, so the caller never tears
	 * down what they still use (a Spark context: one trace per task still running).
	 */
	@Test
	void closeWaitsForTheTasksStillRunningAfterAFailure() {
		final AtomicInteger ended = new AtomicInteger();
		final java.util.concurrent.CountDownLatch started = new java.util.concurrent.CountDownLatch(1);
		final Parallel p = new Parallel(2);
		assertThrows(OverlapLensException.class, () -> {
			try (Parallel q = p) {
				q.inOrder(2, i -> {
					if (i == 0) {
						try {
							started.await();
						}
						catch (final InterruptedException e) {
							throw new IllegalStateException(e);
						}
						throw new OverlapLensException("tile 0: missing");
					}
					started.countDown();
					// busy, deaf to the interrupt, for 300 ms
					final long until = System.nanoTime() + 300_000_000L;
					while (System.nanoTime() < until) Thread.onSpinWait();
					ended.incrementAndGet();
					return i;
				}, (i, v) -> {});
			}
		});
		assertEquals(1, ended.get(), "the other task ended before close() returned");
		assertTrue(p.drained());
	}
}
