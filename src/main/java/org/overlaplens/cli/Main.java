package org.overlaplens.cli;

import java.io.PrintWriter;
import java.util.List;
import java.util.concurrent.Callable;

import org.overlaplens.OverlapLensException;
import org.overlaplens.util.Software;

import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Spec;

/**
 * The command line (README, "Command line"). Each subcommand only parses options and calls one
 * pipeline; errors reach the user as one line on stderr (stack traces only with --debug).
 */
@Command(name = "overlap-lens", mixinStandardHelpOptions = true, versionProvider = Main.Version.class,
	description = "Measures the lens distortion of TEM camera tiles from their overlaps and writes the " +
		"correction into TrakEM2 projects, render transform specs or corrected tile images.",
	subcommands = { SynthCommand.class, FeaturesCommand.class, EstimateCommand.class, FitCommand.class,
		ApplyCommand.class, UndistortCommand.class, DemoCommand.class, PlanCommand.class, CommandLine.HelpCommand.class })
public final class Main implements Callable<Integer> {

	/** Exit status for bad input or a failed run (picocli uses 2 for bad usage). */
	public static final int EXIT_FAILURE = 1;
	/** Exit status for bad usage: an unknown option, a missing argument, no command at all. */
	public static final int EXIT_USAGE = 2;

	@Spec
	CommandSpec spec;

	/** No command: that is bad usage too (a script that lost its arguments must not look successful). */
	@Override
	public Integer call() {
		spec.commandLine().usage(spec.commandLine().getErr());
		return EXIT_USAGE;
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
				.getMessage().replace('\n', ' ') + suggestions(ex) +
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

	/**
	 * picocli's "did you mean" for a mistyped option or command (the candidates its
	 * UnmatchedArgumentException.printSuggestions would print), kept on the one line: "; did you mean --threads?".
	 */
	static String suggestions(final CommandLine.ParameterException ex) {
		if (!(ex instanceof CommandLine.UnmatchedArgumentException)) return "";
		final List<String> s = ((CommandLine.UnmatchedArgumentException) ex).getSuggestions();
		if (s == null || s.isEmpty()) return "";
		return "; did you mean " + String.join(" or ", s.subList(0, Math.min(3, s.size()))) + "?";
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
			// the same name, version and commit as result.json's "software"
			return new String[] { Software.running().describe() };
		}
	}
}
