package org.overlaplens.util;

import java.io.IOException;
import java.io.StringReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.overlaplens.OverlapLensException;

import com.google.gson.stream.JsonReader;
import com.google.gson.stream.JsonToken;

/**
 * JSON reading through gson's streaming reader (Fiji ships gson) and a small writer of our own. Objects
 * become {@link LinkedHashMap} (key order kept), arrays {@link List}, numbers {@link Double}, and
 * true/false/null their Java values. Writing is deterministic: keys in insertion order, two-space
 * indent, arrays of numbers and short strings on one line, doubles as {@link Double#toString} (exact round
 * trip), integral Integer/Long plainly, non-finite numbers as null. gson's writer cannot give these bytes
 * (it puts every array element on a line of its own when indenting, and writes NaN as NaN or refuses it),
 * so result.json and the other outputs keep this writer.
 */
public final class Json {

	private Json() {}

	/**
	 * The JSON value of a UTF-8 file, with one-line errors naming the
	 * file: "cannot read: ..." or "is not valid JSON: line L, column C: ...".
	 */
	public static Object read(final Path file) {
		final String text;
		try {
			text = new String(Files.readAllBytes(file), StandardCharsets.UTF_8);
		}
		catch (final IOException e) {
			throw OverlapLensException.inFile(file, "cannot read: " + AtomicFiles.describe(e));
		}
		try {
			return parse(text);
		}
		catch (final ParseException e) {
			throw OverlapLensException.inFile(file, "is not valid JSON: " + e.getMessage());
		}
	}

	/** Thrown for malformed text; the message says where. Callers add the file name. */
	public static final class ParseException extends Exception {
		private static final long serialVersionUID = 1L;

		ParseException(final String message) {
			super(message);
		}
	}

	public static Object parse(final String text) throws ParseException {
		// a UTF-8 byte order mark (Windows editors write one) is no part of the JSON text
		final String t = text.startsWith("\uFEFF") ? text.substring(1) : text;
		final JsonReader r = new JsonReader(new StringReader(t));
		final Object value;
		try {
			value = value(r, 0);
		}
		catch (final IOException e) {
			throw error(r, e.getMessage());
		}
		try {
			if (r.peek() == JsonToken.END_DOCUMENT) return value;
		}
		catch (final IOException e) {
			// gson refuses a second value or stray text with its advice to parse leniently: say what it is
		}
		throw error(r, "unexpected text after the JSON value");
	}

	/** Deeper nesting is refused (gson's own limit; old gson has none, so we count as well). */
	private static final int MAX_DEPTH = 255;

	private static Object value(final JsonReader r, final int depth) throws IOException, ParseException {
		switch (r.peek()) {
			case BEGIN_OBJECT: {
				if (depth >= MAX_DEPTH) throw error(r, "nested too deeply");
				final Map<String, Object> m = new LinkedHashMap<>();
				r.beginObject();
				while (r.hasNext()) {
					final String key = r.nextName();
					m.put(key, value(r, depth + 1));
				}
				r.endObject();
				return m;
			}
			case BEGIN_ARRAY: {
				if (depth >= MAX_DEPTH) throw error(r, "nested too deeply");
				final List<Object> l = new ArrayList<>();
				r.beginArray();
				while (r.hasNext())
					l.add(value(r, depth + 1));
				r.endArray();
				return l;
			}
			case STRING:
				return r.nextString();
			case NUMBER:
				// gson checked the JSON number syntax; Double.valueOf gives the nearest double (1e999: infinity)
				return Double.valueOf(r.nextString());
			case BOOLEAN:
				return r.nextBoolean();
			case NULL:
				r.nextNull();
				return null;
			default:
				throw error(r, "unexpected end of JSON");
		}
	}

	/** gson's " at line L column C path P" (its messages and its reader's toString end so). */
	private static final Pattern LOCATION = Pattern.compile(" at line (\\d+) column (\\d+) path .*$");

	/**
	 * One line "line L, column C: what" from gson's message (its location moved to the front, the link to
	 * its troubleshooting page that follows on a second line dropped) or from ours at the reader's place.
	 */
	private static ParseException error(final JsonReader r, final String message) {
		String m = message == null ? "malformed JSON" : message;
		final int nl = m.indexOf('\n');
		if (nl >= 0) m = m.substring(0, nl);
		Matcher at = LOCATION.matcher(m);
		final String what;
		if (at.find()) what = m.substring(0, at.start());
		else {
			what = m;
			at = LOCATION.matcher(r.toString());
			if (!at.find()) return new ParseException(describe(what));
		}
		return new ParseException("line " + at.group(1) + ", column " + at.group(2) + ": " + describe(what));
	}

	/** gson's wording in ours; its advice to parse leniently is not for the user of a file. */
	private static String describe(final String what) {
		if (what.startsWith("Use JsonReader.set")) return "malformed JSON";
		if (what.equals("End of input")) return "unexpected end of JSON";
		if (what.equals("Expected name")) return "expected a quoted key";
		if (what.startsWith("Nesting limit")) return "nested too deeply";
		return what.isEmpty() ? "malformed JSON" : Character.toLowerCase(what.charAt(0)) + what.substring(1);
	}

	/** A double[] as the list a JSON tree holds (what {@link #parse} gives back for it). */
	public static List<Object> list(final double[] v) {
		final List<Object> l = new java.util.ArrayList<>(v.length);
		for (final double d : v) l.add(d);
		return l;
	}

	public static String write(final Object value) {
		final StringBuilder sb = new StringBuilder();
		write(value, sb, 0);
		sb.append('\n');
		return sb.toString();
	}

	private static void write(final Object v, final StringBuilder sb, final int indent) {
		if (v == null) sb.append("null");
		else if (v instanceof String) quote((String) v, sb);
		else if (v instanceof Boolean) sb.append(v);
		else if (v instanceof Integer || v instanceof Long || v instanceof Short || v instanceof Byte) sb.append(v);
		else if (v instanceof Number) {
			final double d = ((Number) v).doubleValue();
			if (Double.isFinite(d)) sb.append(Double.toString(d));
			else sb.append("null");
		}
		else if (v instanceof Map) {
			final Map<?, ?> m = (Map<?, ?>) v;
			if (m.isEmpty()) {
				sb.append("{}");
				return;
			}
			sb.append("{\n");
			final Iterator<? extends Map.Entry<?, ?>> it = m.entrySet().iterator();
			while (it.hasNext()) {
				final Map.Entry<?, ?> e = it.next();
				pad(sb, indent + 1);
				quote(String.valueOf(e.getKey()), sb);
				sb.append(": ");
				write(e.getValue(), sb, indent + 1);
				if (it.hasNext()) sb.append(',');
				sb.append('\n');
			}
			pad(sb, indent);
			sb.append('}');
		}
		else if (v instanceof Iterable || v instanceof double[] || v instanceof int[] || v instanceof Object[]) {
			final List<Object> items = asList(v);
			final boolean flat = items.stream().allMatch(o -> o == null || o instanceof Number || o instanceof Boolean ||
				o instanceof String && ((String) o).length() < 40);
			if (items.isEmpty()) {
				sb.append("[]");
				return;
			}
			if (flat) {
				sb.append('[');
				for (int i = 0; i < items.size(); i++) {
					if (i > 0) sb.append(", ");
					write(items.get(i), sb, indent);
				}
				sb.append(']');
				return;
			}
			sb.append("[\n");
			for (int i = 0; i < items.size(); i++) {
				pad(sb, indent + 1);
				write(items.get(i), sb, indent + 1);
				if (i + 1 < items.size()) sb.append(',');
				sb.append('\n');
			}
			pad(sb, indent);
			sb.append(']');
		}
		else throw new IllegalArgumentException("not a JSON value: " + v.getClass().getName());
	}

	private static List<Object> asList(final Object v) {
		final List<Object> out = new ArrayList<>();
		if (v instanceof double[]) for (final double d : (double[]) v) out.add(d);
		else if (v instanceof int[]) for (final int d : (int[]) v) out.add(d);
		else if (v instanceof Object[]) for (final Object o : (Object[]) v) out.add(o);
		else for (final Object o : (Iterable<?>) v) out.add(o);
		return out;
	}

	private static void pad(final StringBuilder sb, final int indent) {
		for (int i = 0; i < indent; i++) sb.append("  ");
	}

	private static void quote(final String s, final StringBuilder sb) {
		sb.append('"');
		for (int i = 0; i < s.length(); i++) {
			final char c = s.charAt(i);
			switch (c) {
				case '"': sb.append("\\\""); break;
				case '\\': sb.append("\\\\"); break;
				case '\n': sb.append("\\n"); break;
				case '\r': sb.append("\\r"); break;
				case '\t': sb.append("\\t"); break;
				default:
					if (c < 0x20) sb.append(String.format("\\u%04x", (int) c));
					else sb.append(c);
			}
		}
		sb.append('"');
	}
}
