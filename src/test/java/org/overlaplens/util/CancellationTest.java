package org.overlaplens.util;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;

import org.junit.jupiter.api.Test;
import org.overlaplens.OverlapLensException;

class CancellationTest {

	@Test
	void checkThrowsOnlyUnderARequestedStop() {
		Cancellation.check(); // no request installed: nothing happens
		assertEquals("ok", Cancellation.during(() -> false, () -> {
			Cancellation.check();
			return "ok";
		}));
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> Cancellation.during(() -> true,
			() -> {
				Cancellation.check();
				return null;
			}));
		assertEquals(OverlapLensException.Kind.CANCELLED, e.kind());
		Cancellation.check(); // and it is gone after the run
	}

	/** Parallel's workers see the caller's request and stop before their next chunk, on one thread or several. */
	@Test
	void parallelStopsBetweenChunks() {
		for (final int threads : new int[] { 1, 3 }) {
			final AtomicBoolean stop = new AtomicBoolean();
			final AtomicInteger chunks = new AtomicInteger();
			try (Parallel p = new Parallel(threads)) {
				final OverlapLensException e = assertThrows(OverlapLensException.class, () -> Cancellation.during(stop::get,
					() -> p.mapChunks(1000, 100, (from, to) -> {
						if (chunks.incrementAndGet() == 5) stop.set(true);
						return null;
					})));
				assertEquals(OverlapLensException.Kind.CANCELLED, e.kind(), threads + " threads");
			}
			// with one thread exactly the 5 chunks before the stop ran; with more, at most those already started
			if (threads == 1) assertEquals(5, chunks.get());
			assertFalse(chunks.get() == 100, "stopped early");
		}
	}
}
