package org.overlaplens.util;

import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Supplier;

import org.overlaplens.OverlapLensException;

/**
 * The options of one command, in the order the command line's help, the docs' table and result.json's
 * "options" list them: {@link OptionSpec}s of one options object {@code O}, and where a fresh one (the
 * defaults) comes from.
 */
public final class OptionSet<O> {

	private final Supplier<O> fresh;
	private final List<OptionSpec<O>> specs;

	private OptionSet(final Supplier<O> fresh, final List<OptionSpec<O>> specs) {
		this.fresh = fresh;
		this.specs = Collections.unmodifiableList(new ArrayList<>(specs));
		final java.util.Set<String> seen = new java.util.HashSet<>();
		for (final OptionSpec<O> s : specs)
			if (!seen.add(s.name()) || s.key() != null && !seen.add("key:" + s.key()))
				throw new IllegalArgumentException("option " + s.name() + " declared twice");
	}

	@SafeVarargs
	public static <O> OptionSet<O> of(final Supplier<O> fresh, final List<OptionSpec<O>>... groups) {
		final List<OptionSpec<O>> all = new ArrayList<>();
		for (final List<OptionSpec<O>> g : groups) all.addAll(g);
		return new OptionSet<>(fresh, all);
	}

	public List<OptionSpec<O>> specs() {
		return specs;
	}

	/** A fresh options object: every option at its default. */
	public O defaults() {
		return fresh.get();
	}

	/** The option named {@code name} on the command line ({@code --norm}) or in Fiji ({@code norm}); null if none. */
	public OptionSpec<O> find(final String name) {
		for (final OptionSpec<O> s : specs)
			if (s.name().equals(name) || s.fijiName().equals(name)) return s;
		return null;
	}

	/** The default of {@code s} as the help and the docs show it. */
	public String defaultText(final OptionSpec<O> s) {
		return s.defaultText(fresh.get());
	}

	/** Each option's bounds ({@link OptionSpec#check}), in declaration order. */
	public void check(final O o) {
		for (final OptionSpec<O> s : specs) s.check(o);
	}

	/**
	 * Refuses an options object without a value for a required option ("--model is required"), for callers that
	 * did not come through the command line (which refuses it as bad usage).
	 */
	public void checkRequired(final O o) {
		for (final OptionSpec<O> s : specs)
			if (s.isRequired() && s.get(o) == null) throw OverlapLensException.badOption(s.name() +
				" is required");
	}

	/** result.json's "options": each option with a key, in declaration order. */
	public Map<String, Object> toMap(final O o) {
		final Map<String, Object> m = new LinkedHashMap<>();
		for (final OptionSpec<O> s : specs) {
			if (s.key() == null) continue;
			final Object v = s.recorded(o);
			if (v != OptionSpec.OMIT) m.put(s.key(), v);
		}
		return m;
	}
}
