package org.overlaplens.fiji;

import java.io.File;
import java.lang.reflect.Field;
import java.util.ArrayList;
import java.util.List;

import org.overlaplens.util.NumberText;
import org.overlaplens.util.OptionSet;
import org.overlaplens.util.OptionSpec;
import org.scijava.ItemVisibility;
import org.scijava.plugin.Parameter;
import org.scijava.service.Service;

/**
 * A Fiji command's side of its option set: each parameter named as an option's {@link OptionSpec#fijiName()}
 * gives its value to that option when the command runs, and the macro line is made from the parameters.
 * SciJava reads labels, tooltips, bounds and choices from annotations, which take only constants: the
 * parameters name the options model's constants ({@code OptionSpec.Fiji}-style texts of each spec class), and
 * {@code FijiParametersTest}-style tests hold every annotation to its option (a DynamicCommand could take them at
 * run time, but SciJava's CommandService.run returns null for one, which would break every script calling us).
 */
final class ModelParameters {

	private ModelParameters() {}

	/** The command's parameter fields (not services, the context or headings), in declaration order. */
	static List<Field> fields(final Class<?> type, final boolean withHeadings) {
		final List<Class<?>> chain = new ArrayList<>();
		for (Class<?> c = type; c != null && c != Object.class; c = c.getSuperclass()) chain.add(0, c);
		final List<Field> out = new ArrayList<>();
		for (final Class<?> c : chain)
			for (final Field f : c.getDeclaredFields()) {
				final Parameter p = f.getAnnotation(Parameter.class);
				if (p == null || Service.class.isAssignableFrom(f.getType()) || f.getType() == org.scijava.Context.class)
					continue;
				if (!withHeadings && p.visibility() == ItemVisibility.MESSAGE) continue;
				f.setAccessible(true);
				out.add(f);
			}
		return out;
	}

	/** Each parameter that is an option into {@code o} (an empty text: the option's default). */
	static <O> O into(final Object command, final OptionSet<O> set, final O o) {
		for (final Field f : fields(command.getClass(), false)) {
			final OptionSpec<O> s = set.find(f.getName());
			if (s == null || s.fijiLabel() == null) continue;
			s.set(o, value(command, f));
		}
		return o;
	}

	/**
	 * The macro line that repeats this run: every parameter, in the dialog's order, with absolute paths (pastes
	 * into the macro editor as it is). Booleans are {@code key=true|false} (ImageJ2's macro layer ignores a bare
	 * key), texts and files in brackets, words and numbers bare; a parameter left out would take the value
	 * remembered from the last run.
	 */
	static <O> String macroLine(final Object command, final String menuLabel, final OptionSet<O> set) {
		final StringBuilder s = new StringBuilder();
		for (final Field f : fields(command.getClass(), false)) {
			final Object v = get(command, f);
			final OptionSpec<O> spec = set.find(f.getName());
			final String text;
			if (f.getType() == File.class) text = "[" + (v == null ? "" : ((File) v).getAbsolutePath()) + "]";
			else if (v instanceof Double || v instanceof Float) text = NumberText.integerOrShortest(((Number) v).doubleValue());
			else if (v instanceof String) text = spec != null && spec.kind() == OptionSpec.Kind.WORD ? v.toString() : "[" +
				v.toString().trim() + "]";
			else text = String.valueOf(v);
			if (s.length() > 0) s.append(' ');
			s.append(f.getName().toLowerCase(java.util.Locale.ROOT)).append('=').append(text);
		}
		return "run(\"" + menuLabel + "\", \"" + s + "\");";
	}

	private static Object value(final Object command, final Field f) {
		final Object v = get(command, f);
		if (v instanceof File) return ((File) v).getPath();
		if (v instanceof Float) return ((Float) v).doubleValue();
		if (v instanceof Short || v instanceof Byte) return ((Number) v).intValue();
		return v;
	}

	private static Object get(final Object command, final Field f) {
		try {
			return f.get(command);
		}
		catch (final IllegalAccessException e) {
			throw new IllegalStateException(e);
		}
	}

}
