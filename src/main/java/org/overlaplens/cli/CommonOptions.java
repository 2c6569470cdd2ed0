package org.overlaplens.cli;

import picocli.CommandLine.Option;

/**
 * Options every subcommand takes (mixed in). {@code --threads} is each command's option set's
 * ({@code EstimateOptionSpecs.threads}: 0 or absent means all cores).
 */
public final class CommonOptions {

	@Option(names = "--debug", description = "Print stack traces on errors.")
	public boolean debug;
}
