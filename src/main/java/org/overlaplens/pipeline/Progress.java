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

	Progress NONE = (stage, message) -> {};

	static Progress console(final PrintWriter out) {
		return (stage, message) -> {
			out.println("[" + stage + "] " + message);
			out.flush();
		};
	}
}
