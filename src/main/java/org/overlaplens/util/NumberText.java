package org.overlaplens.util;

import java.util.Locale;

/**
 * The one number formatter of the tables, reports, messages and figure labels: every form is
 * locale-free (a German Fiji still writes "0.5", never "0,5"), so the same run writes the same bytes
 * everywhere. Whole numbers below 1e15 print as integers ("300", not "300.0") in the forms that say so.
 */
public final class NumberText {

	private NumberText() {}

	/** Whole numbers as integers, everything else as {@link Double#toString} (every digit, round trip). */
	public static String integerOrShortest(final double v) {
		return isSmallInteger(v) ? Long.toString((long) v) : Double.toString(v);
	}

	/** An option's or a cell's value as typed: whole numbers without a decimal point, else 4 digits. */
	public static String asTyped(final double v) {
		return integerOrSignificant(v, 4);
	}

	/** Whole numbers as integers, everything else with {@code digits} significant digits ("%.4g"). */
	public static String integerOrSignificant(final double v, final int digits) {
		return isSmallInteger(v) ? Long.toString((long) v) : significant(v, digits);
	}

	/**
	 * As {@link #integerOrSignificant} without the trailing zeros of a plain decimal ("0.25", not
	 * "0.250000"); exponent forms stay as they are. The CSV tables' form; NaN is "NaN".
	 */
	public static String integerOrTrimmed(final double v, final int digits) {
		if (isSmallInteger(v)) return Long.toString((long) v);
		final String s = significant(v, digits);
		if (s.contains("e") || !s.contains(".")) return s;
		int end = s.length();
		while (s.charAt(end - 1) == '0') end--;
		if (s.charAt(end - 1) == '.') end--;
		return s.substring(0, end);
	}

	/** {@code digits} significant digits, "%.{digits}g". */
	public static String significant(final double v, final int digits) {
		return String.format(Locale.ROOT, "%." + digits + "g", v);
	}

	/** {@code decimals} digits after the point, "%.{decimals}f". */
	public static String fixed(final double v, final int decimals) {
		return String.format(Locale.ROOT, "%." + decimals + "f", v);
	}

	/** Mantissa with {@code decimals} digits after the point and an exponent, "%.{decimals}e". */
	public static String scientific(final double v, final int decimals) {
		return String.format(Locale.ROOT, "%." + decimals + "e", v);
	}

	private static boolean isSmallInteger(final double v) {
		return v == Math.rint(v) && Math.abs(v) < 1e15;
	}
}
