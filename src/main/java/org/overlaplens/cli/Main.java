package org.overlaplens.cli;

import java.io.PrintWriter;

import org.overlaplens.OverlapLensException;

import picocli.CommandLine;
import picocli.CommandLine.Command;

/**
 * The command line (README, "Command line"). Each subcommand only parses options and calls one
 * pipeline; errors reach the user as one line on stderr (stack traces only with --debug).
 */
@Command(name = "overlap-lens", mixinStandardHelpOptions = true, versionProvider = Main.Version.class,
	description = "Measures the lens distortion of TEM camera tiles from their overlaps and writes the " +
		"correction into TrakEM2 projects, render transform specs or corrected tile images.",
	subcommands = { SynthCommand.class, FeaturesCommand.class, EstimateCommand.class, FitCommand.class,
		ApplyCommand.class, UndistortCommand.class, DemoCommand.class, CommandLine.HelpCommand.class })
public final class Main implements Runnable {

	/** Exit status for bad input or a failed run (picocli uses 2 for bad usage). */
	public static final int EXIT_FAILURE = 1;

	@Override
	public void run() {
		CommandLine.usage(this, System.out);
	}

	public static void main(final String[] args) {
		System.exit(run(args, new PrintWriter(System.out, true), new PrintWriter(System.err, true)));
	}

	/** Runs the command line and returns its exit status, writing to the given streams (tests use this). */
	public static int run(final String[] args, final PrintWriter out, final PrintWriter err) {
		final boolean debug = java.util.Arrays.asList(args).contains("--debug");
		final CommandLine cl = new CommandLine(new Main());
		cl.setOut(out);
		cl.setErr(err);
		// bad usage: one line and where to look, not the whole usage text (docs/cli.md: a one-line message)
		cl.setParameterExceptionHandler((ex, a) -> {
			final CommandLine c = ex.getCommandLine();
			err.println((c.getParent() == null ? "overlap-lens" : "overlap-lens " + c.getCommandName()) + ": " + ex
				.getMessage().replace('\n', ' ') +
				" (see: overlap-lens " + (c.getParent() == null ? "" : c.getCommandName() + " ") + "--help)");
			err.flush();
			return c.getCommandSpec().exitCodeOnInvalidInput();
		});
		cl.setExecutionExceptionHandler((ex, commandLine, parseResult) -> {
			if (debug) ex.printStackTrace(err);
			err.println("overlap-lens " + commandLine.getCommandName() + ": " + message(ex, debug));
			err.flush();
			return EXIT_FAILURE;
		});
		int rc;
		try {
			rc = cl.execute(args);
		}
		catch (final Error e) {
			// picocli hands only Exceptions to the handler; an Error (out of memory, a missing class) still
			// deserves one line
			if (debug) e.printStackTrace(err);
			err.println("overlap-lens: " + message(e, debug));
			rc = EXIT_FAILURE;
		}
		out.flush();
		err.flush();
		return rc;
	}

	static String message(final Throwable ex) {
		return message(ex, false);
	}

	/** @param debug the stack trace is printed already: no advice to rerun with --debug */
	static String message(final Throwable ex, final boolean debug) {
		if (ex instanceof OverlapLensException) return ex.getMessage();
		if (ex instanceof OutOfMemoryError) return "out of memory; give Java more heap (e.g. java -Xmx8g -jar ...)";
		// Anything else is our bug: still one line, and --debug shows where.
		return "internal error: " + ex + (debug ? " (stack trace above)" : " (rerun with --debug for the stack trace)");
	}

	static final class Version implements CommandLine.IVersionProvider {
		@Override
		public String[] getVersion() {
			final String v = Main.class.getPackage().getImplementationVersion();
			return new String[] { "overlap-lens " + (v == null ? "(development build)" : v) };
		}
	}
}
