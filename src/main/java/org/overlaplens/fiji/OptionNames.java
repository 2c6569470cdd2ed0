package org.overlaplens.fiji;

import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * The pipelines word their errors for the command line ({@code --offset-tolerance must be ...}, "raise
 * --offset-tolerance"); a Fiji user knows that option as the parameter {@code offsetTolerance}. This turns
 * every {@code --kebab-case} word of a message that is one of the command's parameters in camel case into
 * that parameter's name, and leaves everything else (file names, options the command does not have) as it
 * is, so the options model keeps one wording and each caller names options its own way.
 */
final class OptionNames {

	/** "--word" or "--word-word..." not glued to a preceding word or dash (so "a--b" in a file name stays). */
	private static final Pattern OPTION = Pattern.compile("(?<![\\w-])--([a-z][a-z0-9]*(?:-[a-z0-9]+)*)");

	private OptionNames() {}

	/** {@code message} with each command-line option that is one of {@code parameters} named as the parameter. */
	static String asParameters(final String message, final Set<String> parameters) {
		if (message == null) return null;
		final Matcher m = OPTION.matcher(message);
		final StringBuffer out = new StringBuffer();
		while (m.find()) {
			final String name = camel(m.group(1));
			m.appendReplacement(out, Matcher.quoteReplacement(parameters.contains(name) ? name : m.group()));
		}
		m.appendTail(out);
		return out.toString();
	}

	/** "offset-tolerance" -> "offsetTolerance" (the options model's spelling of a parameter). */
	static String camel(final String kebab) {
		return org.overlaplens.util.OptionSpec.camelCase(kebab);
	}
}
