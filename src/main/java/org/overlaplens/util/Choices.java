package org.overlaplens.util;

import java.util.ArrayList;
import java.util.List;

import org.overlaplens.OverlapLensException;

/**
 * Option values that are one of a few words (--model division, --regularizer r2): enums whose
 * {@code toString()} is the word as the command line, the Fiji command and result.json spell it.
 */
public final class Choices {

	private Choices() {}

	/**
	 * The constant spelled {@code text} in any case ("Auto", "AUTO" and "auto" are one word: picocli takes
	 * option names exactly, but a word's case carries no meaning), or null.
	 */
	public static <E extends Enum<E>> E find(final E[] values, final String text) {
		for (final E e : values) if (e.toString().equalsIgnoreCase(text)) return e;
		return null;
	}

	/** The constant spelled {@code text}; else one line naming the option and the words it takes. */
	public static <E extends Enum<E>> E parse(final String option, final String text, final E[] values) {
		final E e = find(values, text);
		if (e == null) throw OverlapLensException.badOption(option + " '" + text + "': expected one of " + String.join(", ",
			labels(values)));
		return e;
	}

	/** The words, in declaration order. */
	public static <E extends Enum<E>> List<String> labels(final E[] values) {
		final List<String> out = new ArrayList<>();
		for (final E e : values) out.add(e.toString());
		return out;
	}
}
