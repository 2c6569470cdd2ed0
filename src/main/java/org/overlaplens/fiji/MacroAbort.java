package org.overlaplens.fiji;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Set;

import org.overlaplens.OverlapLensException;

/**
 * A failed Overlap Lens command called by an ImageJ macro's {@code run("...", "...")} stops that macro, and a
 * {@code -batch} Fiji exits with {@link #EXIT_FAILED}. Why this is needed: ImageJ2's legacy layer runs the
 * command as a SciJava module and waits for it; a command that cancels itself, or even throws, returns to the
 * macro as if it had worked (measured with imagej-legacy, ImageJ 1.54p), and {@code -batch} exits 0 whatever
 * happened. The interpreter's own {@code abort(message)} is what ImageJ 1.x uses for a macro error: it stops the
 * macro at its next statement, and shows "Macro Error: message in line N" (a dialog, or stderr headless).
 * <p>
 * The command knows that a macro called it because ImageJ's interpreter runs (it waits for the command), and
 * reads the options ImageJ hands it (imagej-legacy makes {@code Macro.getOptions()} see the calling thread's
 * options from the module's thread); a run from the menu or through {@code --run} while no macro runs leaves
 * every macro alone.
 */
final class MacroAbort {

	/** The exit status of a {@code -batch} Fiji whose macro an Overlap Lens command stopped. */
	static final int EXIT_FAILED = 1;

	private MacroAbort() {}

	/** The options of the macro call that runs this command, or null (menu, {@code --run}, no ImageJ 1.x). */
	static String macroOptions() {
		try {
			return ij.macro.Interpreter.getInstance() == null ? null : ij.Macro.getOptions();
		}
		catch (final LinkageError e) {
			return null; // ImageJ 1.x is not there: a SciJava application without it, no macro to stop
		}
	}

	/**
	 * Whether an ImageJ macro runs: the one that waits for this command, also when it gave no options
	 * ({@code run("Estimate Lens Distortion...")} in a headless macro has none).
	 */
	static boolean macroRunning() {
		try {
			return ij.macro.Interpreter.getInstance() != null;
		}
		catch (final LinkageError e) {
			return false;
		}
	}

	/**
	 * Stops the macro that called this command (nothing when none did): {@code message} goes to the Log window
	 * (the caller has logged it already; headless that is stderr) and to ImageJ's macro error; then, when this
	 * JVM was started for {@code -batch}, it exits with {@link #EXIT_FAILED}.
	 */
	static void abortCallingMacro(final String message, final boolean headless) {
		if (!macroRunning()) return;
		final String line = "Overlap Lens: " + message;
		if (!headless) ij.IJ.log(line);
		final ij.macro.Interpreter interpreter = ij.macro.Interpreter.getInstance();
		if (interpreter != null) {
			try {
				interpreter.abort(line);
			}
			catch (final RuntimeException e) {
				// abort reports the error and then throws "Macro canceled" - in our thread, which the macro waits on
				if (!ij.Macro.MACRO_CANCELED.equals(e.getMessage())) throw e;
			}
		}
		if (startedForBatch(System.getProperty("sun.java.command"))) {
			System.err.println(line + " (exit status " + EXIT_FAILED + ")");
			System.exit(EXIT_FAILED);
		}
	}

	/**
	 * Whether the JVM's command line (main class and arguments, as {@code sun.java.command} gives it) asks
	 * ImageJ to run a macro and exit: a {@code -batch} argument ({@code -batch-no-exit} keeps running).
	 */
	static boolean startedForBatch(final String javaCommand) {
		if (javaCommand == null) return false;
		return Arrays.asList(javaCommand.trim().split("\\s+")).contains("-batch");
	}

	/**
	 * The keys of a macro's options string ({@code key=value}, {@code key=[a value]}, a bare {@code key} for a
	 * checked box), lower case, in order.
	 */
	static List<String> keys(final String options) {
		return keys(options, false);
	}

	/** The keys without a value ({@code upsample} rather than {@code upsample=true}), lower case, in order. */
	static List<String> bareKeys(final String options) {
		return keys(options, true);
	}

	private static List<String> keys(final String options, final boolean bareOnly) {
		final List<String> keys = new ArrayList<>();
		if (options == null) return keys;
		int i = 0;
		final int n = options.length();
		while (i < n) {
			while (i < n && Character.isWhitespace(options.charAt(i)))
				i++;
			final int start = i;
			while (i < n && options.charAt(i) != '=' && !Character.isWhitespace(options.charAt(i)))
				i++;
			final boolean bare = i >= n || options.charAt(i) != '=';
			if (i > start && (bare || !bareOnly)) keys.add(options.substring(start, i).toLowerCase(Locale.ROOT));
			if (!bare) {
				i++;
				if (i < n && options.charAt(i) == '[') {
					final int close = options.indexOf(']', i);
					i = close < 0 ? n : close + 1;
				}
				else while (i < n && !Character.isWhitespace(options.charAt(i)))
					i++;
			}
		}
		return keys;
	}

	/**
	 * Refuses a macro option that names none of the command's parameters (a typo such as {@code modle=brown}
	 * would otherwise leave the default in place without a word), and a bare key: ImageJ 1.x's dialogs read a
	 * bare {@code upsample} as a checked box, but ImageJ2's legacy layer reads only {@code key=value}
	 * ({@code Macro.getValue}), so a bare key would be ignored and the remembered value used.
	 */
	static void checkKeys(final String options, final Set<String> parameters) {
		final Set<String> known = new java.util.TreeSet<>();
		for (final String p : parameters)
			known.add(p.toLowerCase(Locale.ROOT));
		for (final String key : keys(options))
			if (!known.contains(key)) throw OverlapLensException.badOption(key + ": no such option of this command " +
				"(one of: " + String.join(", ", known) + ")");
		for (final String key : bareKeys(options))
			throw OverlapLensException.badOption(key + ": give it a value, " + key + "=true or " + key + "=false (a " +
				"bare " + key + " is ignored by ImageJ2's macro layer)");
	}
}
