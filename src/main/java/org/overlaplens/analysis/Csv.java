package org.overlaplens.analysis;

import java.util.Locale;

/** Number formatting for the analysis tables: locale-free, NaN as "NaN", no needless digits. */
final class Csv {

	private Csv() {}

	static String num(final double v) {
		if (Double.isNaN(v)) return "NaN";
		if (v == Math.rint(v) && Math.abs(v) < 1e15) return Long.toString((long) v);
		final String s = String.format(Locale.ROOT, "%.6g", v);
		return s.contains("e") ? s : stripZeros(s);
	}

	private static String stripZeros(final String s) {
		if (!s.contains(".")) return s;
		String t = s.replaceAll("0+$", "");
		if (t.endsWith(".")) t = t.substring(0, t.length() - 1);
		return t;
	}
}
