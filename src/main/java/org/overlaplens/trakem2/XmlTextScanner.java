package org.overlaplens.trakem2;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;
import java.util.Locale;

/**
 * Finds where every start tag, attribute value and end tag lies in the text of an XML document
 * (which a SAX parser does not tell), so the writer can edit a project in place and leave every other
 * character as it was. Runs only on documents the SAX parser has already accepted as well-formed.
 */
final class XmlTextScanner {

	/** One attribute of a start tag: text offsets of its name and its value (between the quotes). */
	static final class Attr {
		final String name;
		/** Start of the whitespace before the name, the name, the value (after the quote), the closing quote. */
		final int spaceStart, nameStart, valueStart, valueEnd;

		Attr(final String name, final int spaceStart, final int nameStart, final int valueStart, final int valueEnd) {
			this.name = name;
			this.spaceStart = spaceStart;
			this.nameStart = nameStart;
			this.valueStart = valueStart;
			this.valueEnd = valueEnd;
		}
	}

	/** One element: its start tag, its attributes, and (unless self-closing) its end tag. */
	static final class Element {
		/** Lower-cased name, as TrakEM2 compares names. */
		final String name;
		/** '<' of the start tag; the '/' of "/>" or the '>'; one past the '>'. */
		final int start, close, end;
		final boolean selfClosing;
		final List<Attr> attrs = new ArrayList<>();
		/** '<' of the end tag and one past its '>' (= end for a self-closing element). */
		int endTagStart, endTagEnd;

		Element(final String name, final int start, final int close, final int end, final boolean selfClosing) {
			this.name = name;
			this.start = start;
			this.close = close;
			this.end = end;
			this.selfClosing = selfClosing;
			this.endTagStart = end;
			this.endTagEnd = end;
		}

		Attr attr(final String lowerName) {
			for (final Attr a : attrs) if (a.name.toLowerCase(Locale.ROOT).equals(lowerName)) return a;
			return null;
		}
	}

	/** The result: elements in document order and the DOCTYPE's internal subset. */
	static final class Result {
		final List<Element> elements = new ArrayList<>();
		/** Offsets of the '<' of "<!DOCTYPE" (-1 when absent), of the '[' + 1 and of the ']' (-1 when no subset). */
		int doctypeStart = -1, subsetStart = -1, subsetEnd = -1;
	}

	private final String t;
	private int p;

	private XmlTextScanner(final String text) {
		this.t = text;
	}

	static Result scan(final String text) {
		return new XmlTextScanner(text).run();
	}

	private Result run() {
		final Result r = new Result();
		final Deque<Element> open = new ArrayDeque<>();
		while (true) {
			final int lt = t.indexOf('<', p);
			if (lt < 0) break;
			p = lt;
			if (t.startsWith("<!--", p)) p = after("-->", p + 4);
			else if (t.startsWith("<![CDATA[", p)) p = after("]]>", p + 9);
			else if (t.startsWith("<?", p)) p = after("?>", p + 2);
			else if (t.startsWith("<!", p)) doctype(r);
			else if (t.startsWith("</", p)) {
				final int gt = t.indexOf('>', p);
				if (gt < 0 || open.isEmpty()) throw new IllegalStateException("unbalanced end tag at " + p);
				final Element e = open.pop();
				e.endTagStart = p;
				e.endTagEnd = gt + 1;
				p = gt + 1;
			}
			else {
				final Element e = startTag();
				r.elements.add(e);
				if (!e.selfClosing) open.push(e);
			}
		}
		if (!open.isEmpty()) throw new IllegalStateException("unclosed element " + open.peek().name);
		return r;
	}

	/** The position after the quote that closes a literal (an unclosed one must not restart the scan at 0). */
	private int closingQuote(final char quote, final int from) {
		final int i = t.indexOf(quote, from);
		if (i < 0) throw new IllegalStateException("unterminated quoted string in the DOCTYPE");
		return i + 1;
	}

	private int after(final String end, final int from) {
		final int i = t.indexOf(end, from);
		if (i < 0) throw new IllegalStateException("unterminated markup");
		return i + end.length();
	}

	/** "<!DOCTYPE name [ ... ]>": the subset may hold quoted strings and comments containing ']' or '>'. */
	private void doctype(final Result r) {
		try {
			doctypeBody(r);
		}
		catch (final RuntimeException e) {
			throw new IllegalStateException(UNTERMINATED_DOCTYPE);
		}
	}

	/** The message of a scan that ran out of text inside the DOCTYPE. */
	static final String UNTERMINATED_DOCTYPE = "the <!DOCTYPE ...> block is not terminated";

	private void doctypeBody(final Result r) {
		r.doctypeStart = p;
		p += 2;
		while (p < t.length()) {
			final char c = t.charAt(p);
			if (c == '"' || c == '\'') p = closingQuote(c, p + 1);
			else if (c == '[') {
				r.subsetStart = ++p;
				while (true) {
					if (t.startsWith("<!--", p)) p = after("-->", p + 4);
					else if (t.startsWith("<?", p)) p = after("?>", p + 2);
					else if (t.charAt(p) == '"' || t.charAt(p) == '\'') p = closingQuote(t.charAt(p), p + 1);
					else if (t.charAt(p) == ']') break;
					else p++;
				}
				r.subsetEnd = p++;
			}
			else if (c == '>') {
				p++;
				return;
			}
			else p++;
		}
		throw new IllegalStateException(UNTERMINATED_DOCTYPE);
	}

	private Element startTag() {
		final int start = p++;
		final int nameStart = p;
		while (!isSpace(t.charAt(p)) && t.charAt(p) != '>' && t.charAt(p) != '/') p++;
		final String name = t.substring(nameStart, p).toLowerCase(Locale.ROOT);
		final List<Attr> attrs = new ArrayList<>();
		while (true) {
			final int spaceStart = p;
			while (isSpace(t.charAt(p))) p++;
			final char c = t.charAt(p);
			if (c == '>' || c == '/') {
				final boolean self = c == '/';
				final int close = p;
				p = t.indexOf('>', p) + 1;
				if (p == 0) throw new IllegalStateException("unterminated start tag at " + start);
				final Element e = new Element(name, start, close, p, self);
				e.attrs.addAll(attrs);
				return e;
			}
			final int an = p;
			while (t.charAt(p) != '=' && !isSpace(t.charAt(p))) p++;
			final String aname = t.substring(an, p);
			while (t.charAt(p) != '"' && t.charAt(p) != '\'') p++;
			final char q = t.charAt(p);
			final int vs = p + 1;
			final int ve = t.indexOf(q, vs);
			if (ve < 0) throw new IllegalStateException("unterminated attribute value at " + an);
			attrs.add(new Attr(aname, spaceStart, an, vs, ve));
			p = ve + 1;
		}
	}

	private static boolean isSpace(final char c) {
		return c == ' ' || c == '\t' || c == '\n' || c == '\r';
	}

	/** Offsets at which lines start (for {@link #lineOf(int[], int)}). */
	static int[] lineStarts(final String text) {
		int n = 1;
		for (int i = 0; i < text.length(); i++) if (text.charAt(i) == '\n') n++;
		final int[] starts = new int[n];
		int k = 1;
		for (int i = 0; i < text.length(); i++) if (text.charAt(i) == '\n') starts[k++] = i + 1;
		return starts;
	}

	/** 1-based line of a text offset, by binary search in the line starts. */
	static int lineOf(final int[] lineStarts, final int offset) {
		int i = java.util.Arrays.binarySearch(lineStarts, offset);
		if (i < 0) i = -i - 2;
		return i + 1;
	}

	/** 1-based line of a text offset. */
	static int lineOf(final String text, final int offset) {
		int line = 1;
		for (int i = 0; i < offset && i < text.length(); i++) if (text.charAt(i) == '\n') line++;
		return line;
	}
}
