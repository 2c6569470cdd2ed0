package org.overlaplens.cli;

import picocli.CommandLine.Option;

/** Options every subcommand takes (mixed in). */
public final class CommonOptions {

	@Option(names = "--debug", description = "Print stack traces on errors.")
	public boolean debug;
}
