package org.overlaplens.util;

import java.util.ArrayList;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * A small JSON reader and writer (Fiji ships no JSON library we may rely on). Objects become
 * {@link LinkedHashMap} (key order kept), arrays {@link List}, numbers {@link Double}, and
 * true/false/null their Java values. Writing is deterministic: keys in insertion order, two-space
 * indent, doubles as {@link Double#toString} (exact round trip), integral Integer/Long plainly,
 * non-finite numbers as null.
 */
public final class Json {

	private Json() {}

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
		final Parser p = new Parser(t);
		p.skipWhitespace();
		final Object value = p.value(0);
		p.skipWhitespace();
		if (p.pos != t.length()) throw p.error("unexpected text after the JSON value");
		return value;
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

	private static final class Parser {
		private static final int MAX_DEPTH = 512;
		final String s;
		int pos;

		Parser(final String s) {
			this.s = s;
		}

		ParseException error(final String what) {
			int line = 1;
			for (int i = 0; i < Math.min(pos, s.length()); i++) if (s.charAt(i) == '\n') line++;
			return new ParseException("line " + line + ": " + what);
		}

		void skipWhitespace() {
			while (pos < s.length() && Character.isWhitespace(s.charAt(pos))) pos++;
		}

		Object value(final int depth) throws ParseException {
			if (depth > MAX_DEPTH) throw error("nested too deeply");
			if (pos >= s.length()) throw error("unexpected end of JSON");
			final char c = s.charAt(pos);
			if (c == '{') return object(depth);
			if (c == '[') return array(depth);
			if (c == '"') return string();
			if (c == '-' || c >= '0' && c <= '9') return number();
			if (s.startsWith("true", pos)) { pos += 4; return Boolean.TRUE; }
			if (s.startsWith("false", pos)) { pos += 5; return Boolean.FALSE; }
			if (s.startsWith("null", pos)) { pos += 4; return null; }
			throw error("unexpected character '" + c + "'");
		}

		Map<String, Object> object(final int depth) throws ParseException {
			final Map<String, Object> m = new LinkedHashMap<>();
			pos++;
			skipWhitespace();
			if (pos < s.length() && s.charAt(pos) == '}') { pos++; return m; }
			while (true) {
				skipWhitespace();
				if (pos >= s.length() || s.charAt(pos) != '"') throw error("expected a quoted key");
				final String key = string();
				skipWhitespace();
				expect(':');
				skipWhitespace();
				m.put(key, value(depth + 1));
				skipWhitespace();
				if (pos < s.length() && s.charAt(pos) == ',') { pos++; continue; }
				expect('}');
				return m;
			}
		}

		List<Object> array(final int depth) throws ParseException {
			final List<Object> l = new ArrayList<>();
			pos++;
			skipWhitespace();
			if (pos < s.length() && s.charAt(pos) == ']') { pos++; return l; }
			while (true) {
				skipWhitespace();
				l.add(value(depth + 1));
				skipWhitespace();
				if (pos < s.length() && s.charAt(pos) == ',') { pos++; continue; }
				expect(']');
				return l;
			}
		}

		void expect(final char c) throws ParseException {
			if (pos >= s.length() || s.charAt(pos) != c) throw error("expected '" + c + "'");
			pos++;
		}

		String string() throws ParseException {
			pos++;
			final StringBuilder sb = new StringBuilder();
			while (true) {
				if (pos >= s.length()) throw error("unterminated string");
				final char c = s.charAt(pos++);
				if (c == '"') return sb.toString();
				if (c != '\\') { sb.append(c); continue; }
				if (pos >= s.length()) throw error("unterminated string");
				final char e = s.charAt(pos++);
				switch (e) {
					case '"': sb.append('"'); break;
					case '\\': sb.append('\\'); break;
					case '/': sb.append('/'); break;
					case 'b': sb.append('\b'); break;
					case 'f': sb.append('\f'); break;
					case 'n': sb.append('\n'); break;
					case 'r': sb.append('\r'); break;
					case 't': sb.append('\t'); break;
					case 'u':
						if (pos + 4 > s.length()) throw error("bad \\u escape");
						try {
							sb.append((char) Integer.parseInt(s.substring(pos, pos + 4), 16));
						}
						catch (final NumberFormatException ex) {
							throw error("bad \\u escape");
						}
						pos += 4;
						break;
					default: throw error("bad escape \\" + e);
				}
			}
		}

		Double number() throws ParseException {
			final int start = pos;
			if (s.charAt(pos) == '-') pos++;
			while (pos < s.length() && "0123456789.eE+-".indexOf(s.charAt(pos)) >= 0) pos++;
			try {
				return Double.valueOf(s.substring(start, pos));
			}
			catch (final NumberFormatException ex) {
				throw error("bad number '" + s.substring(start, pos) + "'");
			}
		}
	}
}
