package org.overlaplens.cli;

import java.util.LinkedHashMap;
import java.util.Map;

import org.overlaplens.util.OptionSet;
import org.overlaplens.util.OptionSpec;

import picocli.CommandLine;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Model.PositionalParamSpec;

/**
 * A command's options made from its {@link OptionSet} ({@code @Command(modelTransformer = ModelOptions.class)}):
 * name, parameter label, type, help with bounds and default, required. picocli converts numbers (a bad number
 * is bad usage, as for any picocli option); the values are kept in {@link Given} and set onto the options object
 * once parsing is over, so a refused word or file is an error of the run, worded by the options model.
 */
public final class ModelOptions implements CommandLine.IModelTransformer {

	/** A command whose options come from an option set. */
	public interface Source {
		Given<?> given();
	}

	/** The values given on the command line, in the order of the option set. */
	public static final class Given<O> {

		final OptionSet<O> set;
		private final Map<OptionSpec<O>, Object> values = new LinkedHashMap<>();

		public Given(final OptionSet<O> set) {
			this.set = set;
		}

		/** {@code o} with every given value set, in declaration order (so each setter sees the ones before it). */
		public O into(final O o) {
			for (final OptionSpec<O> s : set.specs())
				if (values.containsKey(s)) s.set(o, values.get(s));
			return o;
		}

		/** Whether the option named {@code name} was given. */
		public boolean has(final String name) {
			return values.containsKey(set.find(name));
		}

		void put(final OptionSpec<O> s, final Object v) {
			// picocli resets each option to its initial value (null) before parsing: that is not a given value
			if (v != null) values.put(s, v);
		}
	}

	@Override
	public CommandSpec transform(final CommandSpec spec) {
		add(spec, ((Source) spec.userObject()).given());
		return spec;
	}

	private static <O> void add(final CommandSpec spec, final Given<O> given) {
		// --help shows the options under their groups' headings (a group checks nothing: validate(false))
		final Map<String, CommandLine.Model.ArgGroupSpec.Builder> groups = new LinkedHashMap<>();
		for (final OptionSpec<O> s : given.set.specs()) {
			final String help = description(given.set, s);
			final Class<?> type = s.kind().type;
			if (s.position() >= 0) {
				spec.addPositional(PositionalParamSpec.builder().index(Integer.toString(s.position())).paramLabel(s
					.paramLabel()).type(type).description(help).required(s.isRequired()).setter(setter(given, s))
					.build());
				continue;
			}
			final CommandLine.Model.OptionSpec.Builder b = CommandLine.Model.OptionSpec.builder(s.name()).type(type)
				.description(help).required(s.isRequired()).setter(setter(given, s));
			if (s.kind() == OptionSpec.Kind.FLAG) {
				b.arity("0");
				// fallback true: --NAME gives true and --no-NAME false, whatever the default (without it picocli
				// negates the default, so a flag that is on by default would be turned off by --NAME)
				if (s.isNegatable()) b.negatable(true).defaultValue(String.valueOf(s.get(given.set.defaults())))
					.fallbackValue("true");
			}
			else b.paramLabel(s.paramLabel());
			// picocli checks a required option only outside a group that validates nothing
			if (s.group().isEmpty() || s.isRequired()) spec.addOption(b.build());
			else groups.computeIfAbsent(s.group(), g -> CommandLine.Model.ArgGroupSpec.builder().heading(g + ":%n")
				.exclusive(false).multiplicity("0..1").validate(false)).addArg(b.build());
		}
		for (final CommandLine.Model.ArgGroupSpec.Builder g : groups.values()) spec.addArgGroup(g.build());
	}

	private static <O> CommandLine.Model.ISetter setter(final Given<O> given, final OptionSpec<O> s) {
		return new CommandLine.Model.ISetter() {
			@Override
			@SuppressWarnings("unchecked")
			public <T> T set(final T value) {
				given.put(s, value);
				return null;
			}
		};
	}

	/** The help text, then the bounds and the default in parentheses. */
	static <O> String description(final OptionSet<O> set, final OptionSpec<O> s) {
		// a word option lists its words, from the model's enum, so a new word needs no new help text
		final String bounds = s.kind() == OptionSpec.Kind.WORD ? String.join("|", s.words()) : s.boundsText();
		final String def = set.defaultText(s);
		// "required unless --list-tiles" is not a default
		final String d = def.isEmpty() ? "" : def.startsWith("required") ? def : "default: " + def;
		final String tail = bounds.isEmpty() ? d : bounds + (d.isEmpty() ? "" : "; " + d);
		return s.help().replace("%", "%%") + (tail.isEmpty() ? "" : " (" + tail.replace("%", "%%") + ")");
	}
}
