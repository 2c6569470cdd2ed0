package org.overlaplens.util;

import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import java.util.Locale;
import java.util.function.BiConsumer;
import java.util.function.Function;

import org.overlaplens.OverlapLensException;

/**
 * One option of an options object {@code O}, declared once: its command-line name, kind, default (read from
 * a fresh options object), bounds, help text, group, Fiji label and tooltip and result.json key. The command
 * line (picocli), the Fiji commands, validation, result.json's {@code options} and the option table of
 * docs/cli.md are all made from these ({@link OptionSet}); nothing else declares an option.
 * <p>
 * Values arrive typed, as picocli converts them and as SciJava holds them in a command's fields: a
 * {@link Double}, {@link Integer}, {@link Long}, {@link Boolean} or {@link String}; an empty string means
 * "not given" (a Fiji text field left empty).
 */
public final class OptionSpec<O> {

	/** What the value is; decides the command line's type, the Fiji widget and how the value is shown. */
	public enum Kind {
		NUMBER(Double.class), INTEGER(Integer.class), LONG(Long.class), FLAG(Boolean.class),
		/** One of a few words ({@link #words()}). */
		WORD(String.class),
		/** Free text: a list, a range, a file. */
		TEXT(String.class);

		public final Class<?> type;

		Kind(final Class<?> type) {
			this.type = type;
		}
	}

	private final String name;
	private final Kind kind;
	private final Function<O, Object> getter;
	private final BiConsumer<O, Object> setter;
	/** What the option says of itself, shared by {@link #on} with the same option on a larger options object. */
	private final Declared d;
	private Function<O, Object> recorded;

	private static final class Declared {
		String paramLabel = "", help = "", group = "", defaultText, fijiLabel, fijiTip, key;
		double min = Double.NaN, max = Double.NaN;
		boolean minExclusive, maxExclusive, required, negatable;
		List<String> words = Collections.emptyList();
		int position = -1;
	}

	private OptionSpec(final String name, final Kind kind, final Declared d, final Function<O, Object> getter,
		final BiConsumer<O, Object> setter)
	{
		this.name = name;
		this.kind = kind;
		this.d = d;
		this.getter = getter;
		this.setter = setter;
	}

	/** An option whose value the setter takes as the command line or the Fiji field gives it. */
	public static <O> OptionSpec<O> of(final String name, final Kind kind, final Function<O, Object> getter,
		final BiConsumer<O, Object> setter)
	{
		return new OptionSpec<>(name, kind, new Declared(), getter, setter);
	}

	/**
	 * The same option on a larger options object that holds this one's ({@code part}); it shares this one's
	 * declaration, so declare first and derive after.
	 */
	public <P> OptionSpec<P> on(final Function<P, O> part) {
		final OptionSpec<P> s = new OptionSpec<>(name, kind, d, p -> getter.apply(part.apply(p)), (p, v) -> setter
			.accept(part.apply(p), v));
		s.recorded = recorded == null ? null : p -> recorded.apply(part.apply(p));
		return s;
	}

	/** Each option of {@code group} on the larger options object that holds theirs ({@link #on}). */
	public static <O, P> List<OptionSpec<P>> on(final List<OptionSpec<O>> group, final Function<P, O> part) {
		final List<OptionSpec<P>> l = new java.util.ArrayList<>(group.size());
		for (final OptionSpec<O> s : group) l.add(s.on(part));
		return l;
	}

	// --- declaration (each returns this)

	public OptionSpec<O> label(final String paramLabel) {
		d.paramLabel = paramLabel;
		return this;
	}

	/** The command line's help text; "(default: X)" is added where the option has a default. */
	public OptionSpec<O> help(final String help) {
		d.help = help;
		return this;
	}

	public OptionSpec<O> group(final String group) {
		d.group = group;
		return this;
	}

	/** How the default reads where it is not a value (e.g. "all cores", "by cross-validation"). */
	public OptionSpec<O> defaultText(final String text) {
		d.defaultText = text;
		return this;
	}

	/** The Fiji dialog's label and tooltip; the parameter's name is {@link #fijiName()}. */
	public OptionSpec<O> fiji(final String label, final String tooltip) {
		d.fijiLabel = label;
		d.fijiTip = tooltip;
		return this;
	}

	/** The key in result.json's "options", holding the value as the command line spells it. */
	public OptionSpec<O> key(final String key) {
		return key(key, null);
	}

	/** The key in result.json's "options" with the value {@code recorded} gives ({@link #OMIT}: no entry). */
	public OptionSpec<O> key(final String key, final Function<O, Object> recorded) {
		d.key = key;
		this.recorded = recorded;
		return this;
	}

	/** Bounds checked by {@link #check}: {@code min < v} (exclusive) or {@code min <= v}, and {@code v <= max}. */
	public OptionSpec<O> range(final double min, final boolean exclusive, final double max) {
		d.min = min;
		d.minExclusive = exclusive;
		d.max = max;
		return this;
	}

	/** Bounds {@code min <= v < max} ("[min, max)"). */
	public OptionSpec<O> rangeBelow(final double min, final double max) {
		range(min, false, max);
		d.maxExclusive = true;
		return this;
	}

	public OptionSpec<O> words(final List<String> words) {
		d.words = Collections.unmodifiableList(words);
		return this;
	}

	public OptionSpec<O> required() {
		d.required = true;
		return this;
	}

	/** A flag that also has {@code --no-NAME}. */
	public OptionSpec<O> negatable() {
		d.negatable = true;
		return this;
	}

	/** A positional parameter (index {@code i}) rather than an option. */
	public OptionSpec<O> positional(final int i) {
		d.position = i;
		return this;
	}

	/** What {@link #key(String, Function)}'s function returns for an option result.json leaves out. */
	public static final Object OMIT = new Object();

	// --- reading

	public String name() {
		return name;
	}

	public Kind kind() {
		return kind;
	}

	public String paramLabel() {
		return d.paramLabel;
	}

	public String help() {
		return d.help;
	}

	public String group() {
		return d.group;
	}

	public String fijiLabel() {
		return d.fijiLabel;
	}

	public String fijiTip() {
		return d.fijiTip;
	}

	public String key() {
		return d.key;
	}

	public List<String> words() {
		return d.words;
	}

	public boolean isRequired() {
		return d.required;
	}

	public boolean isNegatable() {
		return d.negatable;
	}

	public int position() {
		return d.position;
	}

	public boolean hasBounds() {
		return !Double.isNaN(d.min) || !Double.isNaN(d.max);
	}

	public double min() {
		return d.min;
	}

	public double max() {
		return d.max;
	}

	public boolean minExclusive() {
		return d.minExclusive;
	}

	/** The Fiji parameter (and macro key, lower-cased): the name in camel case, {@code --offset-tolerance} -> offsetTolerance. */
	public String fijiName() {
		return camelCase(name.replaceFirst("^-+", ""));
	}

	/** "offset-tolerance" -> "offsetTolerance": how a Fiji parameter spells a command-line option. */
	public static String camelCase(final String kebab) {
		final StringBuilder s = new StringBuilder(kebab.length());
		boolean up = false;
		for (final char c : kebab.toCharArray()) {
			if (c == '-') up = true;
			else {
				s.append(up ? Character.toUpperCase(c) : c);
				up = false;
			}
		}
		return s.toString();
	}

	/** The value {@code o} holds. */
	public Object get(final O o) {
		return getter.apply(o);
	}

	/** Sets the value; an empty string is "not given" and leaves the default. */
	public void set(final O o, final Object value) {
		if (value == null || value instanceof String && ((String) value).trim().isEmpty()) return;
		setter.accept(o, value instanceof String ? ((String) value).trim() : value);
	}

	/** The value as the command line and the docs spell it (numbers as short as they read back exactly). */
	public String format(final Object v) {
		if (v == null) return "";
		if (v instanceof Double || v instanceof Float) return NumberText.integerOrShortest(((Number) v).doubleValue());
		return v.toString();
	}

	/** The default as the help text and the docs show it: {@link #defaultText} or the value of a fresh {@code o}. */
	public String defaultText(final O fresh) {
		if (d.defaultText != null) return d.defaultText;
		final Object v = get(fresh);
		if (v == null || kind == Kind.FLAG && !(Boolean) v) return "";
		return format(v);
	}

	/** The value for result.json's "options", or {@link #OMIT}. */
	public Object recorded(final O o) {
		if (recorded != null) return recorded.apply(o);
		final Object v = get(o);
		return v instanceof Enum ? v.toString() : v;
	}

	/**
	 * Refuses a value out of its bounds in one line naming the option: "--norm must be a positive number", "--norm
	 * 20000 is too large (at most 10000)", "--folds must be 2..100, not 101".
	 */
	public void check(final O o) {
		if (!hasBounds()) return;
		final Object v = get(o);
		if (!(v instanceof Number)) return;
		final double x = ((Number) v).doubleValue();
		if (kind == Kind.INTEGER || kind == Kind.LONG) {
			if (x < d.min || x > d.max) throw OverlapLensException.badOption(name + " must be " + format(d.min) + ".." +
				format(d.max) + ", not " + v);
			return;
		}
		if (d.maxExclusive) {
			if (!(x >= d.min && x < d.max)) throw OverlapLensException.badOption(name + " must be in [" + format(d.min) + ", " +
				format(d.max) + "), not " + format(x));
			return;
		}
		final boolean low = d.minExclusive ? !(x > d.min) : !(x >= d.min);
		if (low || !Double.isFinite(x)) throw OverlapLensException.badOption(name + (d.min == 0 && d.minExclusive
			? " must be a positive number" : " must be a finite number " + (d.minExclusive ? "> " : ">= ") + format(d.min) +
				", not " + format(x)));
		if (x > d.max) throw OverlapLensException.badOption(name + " " + format(x) + " is too large (at most " +
			format(d.max) + ")");
	}

	/** The bounds as the docs show them: "> 0, <= 10000", "1..9"; empty without bounds. */
	public String boundsText() {
		if (!hasBounds()) return kind == Kind.WORD ? String.join(", ", d.words) : "";
		if (kind == Kind.INTEGER || kind == Kind.LONG) return format(d.min) + ".." + format(d.max);
		if (d.maxExclusive) return "[" + format(d.min) + ", " + format(d.max) + ")";
		return (d.minExclusive ? "> " : ">= ") + format(d.min) + (Double.isFinite(d.max) ? ", <= " + format(d.max) : "");
	}

	/** A word option's value parsed case-insensitively, refused in one line naming the option and its words. */
	public static <E extends Enum<E>> E word(final String option, final Object value, final E[] values) {
		return Choices.parse(option, value.toString(), values);
	}

	@Override
	public String toString() {
		return name + (d.paramLabel.isEmpty() ? "" : " " + d.paramLabel) + " (" + kind.name().toLowerCase(Locale.ROOT) +
			")" + (d.words.isEmpty() ? "" : " " + Arrays.toString(d.words.toArray()));
	}
}
