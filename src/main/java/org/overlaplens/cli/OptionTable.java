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
		String group = null;
		for (final OptionSpec<O> o : set.specs()) {
			if (!o.group().equals(group)) {
				group = o.group();
				s.append("| **").append(cell(group)).append("** | | | | | |\n");
			}
			final String name = o.position() >= 0 ? o.paramLabel() : o.name() + (o.isNegatable() ? ", --no-" + o.name()
				.substring(2) : "") + (o.paramLabel().isEmpty() ? "" : " " + o.paramLabel());
			final String def = o.isRequired() ? "(required)" : set.defaultText(o).isEmpty() ? o.kind() ==
				OptionSpec.Kind.FLAG ? "off" : "" : set.defaultText(o);
			final String takes = o.kind() == OptionSpec.Kind.WORD ? String.join(", ", o.words()) : o.boundsText();
			s.append("| `").append(name).append("` | ").append(cell(def)).append(" | ").append(cell(takes)).append(" | ")
				.append(cell(o.help())).append(" | ").append(o.fijiLabel() == null ? "" : "`" + o.fijiName() + "`").append(
					" | ").append(o.key() == null ? "" : "`" + o.key() + "`").append(" |\n");
		}
		return s.toString();
	}

	private static String cell(final String text) {
		return text.replace("|", "\\|").replace("\n", " ").trim();
	}
}
