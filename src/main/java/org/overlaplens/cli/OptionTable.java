package org.overlaplens.cli;

import org.overlaplens.util.OptionSet;
import org.overlaplens.util.OptionSpec;

/**
 * docs/cli.md's table of a command's options, made from its option set: name and value, default, bounds or
 * words, help, the Fiji parameter and the result.json key. {@code OptionTableTest} fails when the docs' copy
 * differs, and rewrites it when run with {@code -Doverlaplens.writeDocs=true}.
 */
public final class OptionTable {

	private OptionTable() {}

	/** The table in Markdown, a row per option in the set's order, grouped as declared. */
	public static <O> String markdown(final OptionSet<O> set) {
		final StringBuilder s = new StringBuilder();
		s.append("| option | default | takes | what it sets | Fiji | result.json |\n");
		s.append("|---|---|---|---|---|---|\n");
		// each group once, where it first appears (as --help shows them)
		final java.util.Map<String, java.util.List<OptionSpec<O>>> groups = new java.util.LinkedHashMap<>();
		for (final OptionSpec<O> o : set.specs()) groups.computeIfAbsent(o.group(), g -> new java.util.ArrayList<>()).add(o);
		for (final java.util.Map.Entry<String, java.util.List<OptionSpec<O>>> g : groups.entrySet()) {
			s.append("| **").append(cell(g.getKey())).append("** | | | | | |\n");
			for (final OptionSpec<O> o : g.getValue()) row(s, set, o);
		}
		return s.toString();
	}

	private static <O> void row(final StringBuilder s, final OptionSet<O> set, final OptionSpec<O> o) {
		{
			final String name = o.position() >= 0 ? o.paramLabel() : o.name() + (o.isNegatable() ? ", --no-" + o.name()
				.substring(2) : "") + (o.paramLabel().isEmpty() ? "" : " " + o.paramLabel());
			final String def = o.isRequired() ? "(required)" : set.defaultText(o).isEmpty() ? o.kind() ==
				OptionSpec.Kind.FLAG ? "off" : "" : set.defaultText(o);
			final String takes = o.kind() == OptionSpec.Kind.WORD ? String.join(", ", o.words()) : o.boundsText();
			s.append("| `").append(cell(name)).append("` | ").append(cell(def)).append(" | ").append(cell(takes)).append(" | ")
				.append(cell(o.help())).append(" | ").append(o.fijiLabel() == null ? "" : "`" + o.fijiName() + "`").append(
					" | ").append(o.key() == null ? "" : "`" + o.key() + "`").append(" |\n");
		}
	}

	private static String cell(final String text) {
		return text.replace("|", "\\|").replace("\n", " ").trim();
	}
}
