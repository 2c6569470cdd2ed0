package org.overlaplens.pipeline;

import java.io.PrintWriter;
import java.util.Locale;

/**
 * Where a pipeline reports its stages: the console for the CLI, the status bar and progress bar in Fiji.
 * It also carries the user's stop request ({@link #cancelled()}, Fiji's cancel), which the pipelines hand to
 * {@link org.overlaplens.util.Cancellation} so the long loops see it.
 */
public interface Progress {

	/** A stage began or finished; {@code message} is one short line. */
	void stage(String stage, String message);

	/**
	 * Item {@code done} of {@code total} of a long stage is finished (tile 3 of 9), for a progress bar; the
	 * default is a stage line that starts with the count ("3/9 ...").
	 */
	default void step(final String stage, final int done, final int total, final String message) {
		stage(stage, done + "/" + total + " " + message);
	}

	/** Something the user should know but that does not stop the run. */
	default void warning(final String message) {
		stage("warning", message);
	}

	/** Whether the user asked to stop the run; checked between stages and inside the SIFT and fit loops. */
	default boolean cancelled() {
		return false;
	}

	/** The warnings only, for a step whose other lines the caller does not show (apply inside estimate). */
	default Progress warningsOnly() {
		final Progress all = this;
		return new Progress() {

			@Override
			public void stage(final String stage, final String message) {
				// not shown
			}

			@Override
			public void step(final String stage, final int done, final int total, final String message) {
				// not shown
			}

			@Override
			public void warning(final String message) {
				all.warning(message);
			}

			@Override
			public boolean cancelled() {
				return all.cancelled();
			}
		};
	}

	Progress NONE = (stage, message) -> {};

	/** "3/9, 12.4 s": the count and the seconds since {@code startNanos}, as the console shows a step. */
	static String count(final int done, final int total, final long startNanos) {
		return String.format(Locale.ROOT, "%d/%d, %.1f s", done, total, (System.nanoTime() - startNanos) * 1e-9);
	}

	/** "[stage] message" lines (estimate, demo); steps as "[stage 3/9, 12.4 s] message", seconds since the start. */
	static Progress console(final PrintWriter out) {
		final long start = System.nanoTime();
		return new Progress() {

			@Override
			public void stage(final String stage, final String message) {
				out.println("[" + stage + "] " + message);
				out.flush();
			}

			@Override
			public void step(final String stage, final int done, final int total, final String message) {
				stage(stage + " " + count(done, total, start), message);
			}
		};
	}

	/** Plain lines, warnings as "warning: message", steps as "3/9, 12.4 s: message" (apply, undistort, synth). */
	static Progress lines(final PrintWriter out) {
		final long start = System.nanoTime();
		return new Progress() {

			@Override
			public void stage(final String stage, final String message) {
				out.println(message);
				out.flush();
			}

			@Override
			public void step(final String stage, final int done, final int total, final String message) {
				stage(stage, count(done, total, start) + ": " + message);
			}

			@Override
			public void warning(final String message) {
				out.println("warning: " + message);
				out.flush();
			}
		};
	}
}
