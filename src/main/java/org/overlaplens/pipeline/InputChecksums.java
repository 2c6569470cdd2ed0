package org.overlaplens.pipeline;

import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.Future;

import org.overlaplens.OverlapLensException;
import org.overlaplens.util.Parallel;

/**
 * SHA-256 of the inputs for result.json. Hashing reads every byte of every tile (0.15 s per 150 MB 8-bit
 * 12288 px tile from the page cache, more from disk), while SIFT reads only the overlaps; so with more
 * than one thread the files are hashed one after another on one background thread while the features are
 * extracted, and the digests are collected at the end. The digests are the same either way.
 */
final class InputChecksums implements AutoCloseable {

	/** The caller and one background thread; null when hashing on demand. */
	private final Parallel parallel;
	private final Map<Path, CompletableFuture<String>> digests = new LinkedHashMap<>();
	private final Future<?> hashing;
	private volatile long busyNanos;

	InputChecksums(final List<Path> files, final boolean background) {
		if (!background) {
			parallel = null;
			hashing = null;
			return;
		}
		for (final Path f : files) digests.putIfAbsent(f, new CompletableFuture<>());
		parallel = new Parallel(2);
		hashing = parallel.background(() -> {
			for (final Map.Entry<Path, CompletableFuture<String>> e : digests.entrySet()) {
				if (Thread.currentThread().isInterrupted()) break;
				try {
					e.getValue().complete(timed(e.getKey()));
				}
				catch (final RuntimeException | Error x) {
					e.getValue().completeExceptionally(x);
				}
			}
			return null;
		});
	}

	private String timed(final Path f) {
		final long t = System.nanoTime();
		try {
			return Checksums.sha256(f);
		}
		finally {
			busyNanos += System.nanoTime() - t;
		}
	}

	/** The file's SHA-256 (hex), waiting for the background hash if need be. */
	String get(final Path file) {
		final Future<String> f = digests.get(file);
		if (f == null) return timed(file);
		try {
			return f.get();
		}
		catch (final InterruptedException e) {
			Thread.currentThread().interrupt();
			throw OverlapLensException.inFile(file, "interrupted while computing its checksum");
		}
		catch (final ExecutionException e) {
			final Throwable c = e.getCause();
			if (c instanceof RuntimeException) throw (RuntimeException) c;
			if (c instanceof Error) throw (Error) c;
			throw new IllegalStateException(c);
		}
	}

	/**
	 * A digest computed elsewhere (a Spark executor that read the file anyway); ignored while hashing in the
	 * background, which hashes every file itself.
	 */
	void known(final Path file, final String sha256) {
		if (parallel == null && sha256 != null) digests.putIfAbsent(file, CompletableFuture.completedFuture(sha256));
	}

	/** Seconds spent hashing (on whichever thread). */
	double seconds() {
		return busyNanos * 1e-9;
	}

	/** Stops hashing that is no longer wanted (a failed run). */
	@Override
	public void close() {
		if (parallel == null) return;
		hashing.cancel(true);
		parallel.close();
		for (final CompletableFuture<String> d : digests.values()) d.cancel(false);
	}
}
