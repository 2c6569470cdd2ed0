package org.overlaplens.pipeline;

import java.io.PrintWriter;

/** Where a pipeline reports its stages: the console for the CLI, the status bar in Fiji. */
public interface Progress {

	/** A stage began or finished; {@code message} is one short line. */
	void stage(String stage, String message);

	/** Something the user should know but that does not stop the run. */
	default void warning(final String message) {
		stage("warning", message);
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
			public void warning(final String message) {
				all.warning(message);
			}
		};
	}

	Progress NONE = (stage, message) -> {};

	/** "[stage] message" lines (estimate, demo). */
	static Progress console(final PrintWriter out) {
		return (stage, message) -> {
			out.println("[" + stage + "] " + message);
			out.flush();
		};
	}

	/** Plain lines, warnings as "warning: message" (apply, undistort). */
	static Progress lines(final PrintWriter out) {
		return new Progress() {

			@Override
			public void stage(final String stage, final String message) {
				out.println(message);
				out.flush();
			}

			@Override
			public void warning(final String message) {
				out.println("warning: " + message);
				out.flush();
			}
		};
	}
}
