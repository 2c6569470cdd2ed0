package org.overlaplens.cli;

import org.overlaplens.OverlapLensException;

import picocli.CommandLine.Option;

/** Options every subcommand takes (mixed in). */
public final class CommonOptions {

	@Option(names = "--debug", description = "Print stack traces on errors.")
	public boolean debug;

	/**
	 * Every command's {@code --threads N}: absent or 0 means all cores, as the Fiji commands' 0 does; a negative
	 * count is refused naming the option. Results never depend on it.
	 */
	static int threads(final Integer n) {
		if (n == null || n == 0) return Runtime.getRuntime().availableProcessors();
		if (n < 0) throw OverlapLensException.badOption("--threads must be 0 (all cores) or a positive count, not " + n);
		return n;
	}
}
