package org.overlaplens.util;

import java.util.concurrent.Callable;
import java.util.function.BooleanSupplier;
import java.util.function.Supplier;

import org.overlaplens.OverlapLensException;

/**
 * A user's request to stop a run (Fiji's cancel), seen by the long loops without a token in every
 * signature: a pipeline installs the request's test for the thread that runs it ({@link #during}),
 * {@link Parallel} carries it to its workers and checks it before every chunk (so SIFT's passes stop
 * within one chunk), and the fit's iterations and the sweep's cells call {@link #check()}. A stopped run
 * ends in an {@link OverlapLensException} of kind {@link OverlapLensException.Kind#CANCELLED}, which the
 * pipelines treat as any failure: no result.json, no corrected.xml. Without a request, check() costs one
 * thread-local read.
 */
public final class Cancellation {

	private static final ThreadLocal<BooleanSupplier> CURRENT = new ThreadLocal<>();

	private Cancellation() {}

	/** Runs work on this thread with {@code requested} as its stop test (nested runs restore the outer one). */
	public static <T> T during(final BooleanSupplier requested, final Supplier<T> work) {
		final BooleanSupplier outer = CURRENT.get();
		CURRENT.set(requested);
		try {
			return work.get();
		}
		finally {
			if (outer == null) CURRENT.remove();
			else CURRENT.set(outer);
		}
	}

	/** Throws the CANCELLED error when a stop was requested for the work this thread does. */
	public static void check() {
		final BooleanSupplier c = CURRENT.get();
		if (c != null && c.getAsBoolean()) throw cancelled();
	}

	/** The error a stopped run ends in (one line, as every message). */
	public static OverlapLensException cancelled() {
		return new OverlapLensException(OverlapLensException.Kind.CANCELLED, "cancelled: no result was written");
	}

	/** {@code task} as a pool thread should run it: under the caller's stop test, checked first. */
	static <T> Callable<T> carried(final Callable<T> task) {
		final BooleanSupplier c = CURRENT.get();
		if (c == null) return task;
		return () -> {
			final BooleanSupplier outer = CURRENT.get();
			CURRENT.set(c);
			try {
				check();
				return task.call();
			}
			finally {
				if (outer == null) CURRENT.remove();
				else CURRENT.set(outer);
			}
		};
	}
}
