package org.overlaplens.trakem2;

import java.nio.file.Path;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.overlaplens.OverlapLensException;

/** An element's attributes with typed access and messages that name file, line, element and attribute. */
final class XmlAttributes {

	private static final Pattern MATRIX = Pattern.compile("\\s*matrix\\s*\\(([^()]*)\\)\\s*");

	final Path file;
	final int line;
	final String element;
	final Map<String, String> m;

	XmlAttributes(final Path file, final int line, final String element, final Map<String, String> m) {
		this.file = file;
		this.line = line;
		this.element = element;
		this.m = m;
	}

	String get(final String name) {
		return m.get(name);
	}

	OverlapLensException error(final String what) {
		return OverlapLensException.atLine(file, line, "<" + element + "> " + what);
	}

	String required(final String name) {
		final String v = m.get(name);
		if (v == null) throw error("has no " + name + " attribute");
		return v;
	}

	double real(final String name, final double dflt) {
		final String v = m.get(name);
		if (v == null) return dflt;
		try {
			final double d = Double.parseDouble(v.trim());
			if (Double.isFinite(d)) return d;
		}
		catch (final NumberFormatException e) {
			// reported below
		}
		throw error(name + "=\"" + v + "\" is not a number");
	}

	int integer(final String name) {
		final double d = real(name, Double.NaN);
		if (Double.isNaN(d)) throw error("has no " + name + " attribute");
		if (d != Math.rint(d) || Math.abs(d) > Integer.MAX_VALUE) throw error(name + "=\"" + m.get(name) + "\" is not an integer");
		return (int) d;
	}

	int positiveInt(final String name) {
		required(name);
		final int v = integer(name);
		if (v < 1) throw error(name + "=\"" + m.get(name) + "\" must be positive");
		return v;
	}

	double[] matrix(final String name) {
		final String v = m.get(name);
		if (v == null) return new double[] { 1, 0, 0, 1, 0, 0 };
		final Matcher mm = MATRIX.matcher(v);
		final String[] parts = mm.matches() ? mm.group(1).split(",", -1) : new String[0];
		if (parts.length != 6) throw error(name + "=\"" + v + "\" is not matrix(a,b,c,d,e,f) with six numbers");
		final double[] out = new double[6];
		for (int i = 0; i < 6; i++) {
			try {
				out[i] = Double.parseDouble(parts[i].trim());
			}
			catch (final NumberFormatException e) {
				throw error(name + "=\"" + v + "\" is not matrix(a,b,c,d,e,f) with six numbers");
			}
			if (!Double.isFinite(out[i])) throw error(name + "=\"" + v + "\" has a value that is not finite");
		}
		return out;
	}
}
