package org.overlaplens.trakem2;

/**
 * The small pieces of XML text TrakEM2 files are made of, shared by the project creator and the
 * writer so both emit the same spelling (attribute escaping, numbers, the affine string).
 */
public final class XmlText {

	private XmlText() {}

	/** Escapes an attribute value for a double-quoted attribute. */
	public static String escapeAttribute(final String s) {
		final StringBuilder b = new StringBuilder(s.length() + 8);
		for (int i = 0; i < s.length(); i++) {
			final char c = s.charAt(i);
			switch (c) {
				case '&':
					b.append("&amp;");
					break;
				case '<':
					b.append("&lt;");
					break;
				case '>':
					b.append("&gt;");
					break;
				case '"':
					b.append("&quot;");
					break;
				case '\n':
					b.append("&#10;");
					break;
				case '\r':
					b.append("&#13;");
					break;
				case '\t':
					b.append("&#9;");
					break;
				default:
					b.append(c);
			}
		}
		return b.toString();
	}

	/** TrakEM2 stores a '"' in a title as "^#^" (and reads it back the same way). */
	public static String encodeTitle(final String title) {
		return escapeAttribute(title.replace("\"", "^#^"));
	}

	public static String decodeTitle(final String stored) {
		return stored.replace("^#^", "\"");
	}

	/** The java.awt.geom.AffineTransform order TrakEM2 writes: matrix(a,b,c,d,e,f). */
	public static String matrix(final double[] abcdef) {
		final StringBuilder b = new StringBuilder("matrix(");
		for (int i = 0; i < 6; i++) {
			if (i > 0) b.append(',');
			b.append(Double.toString(abcdef[i]));
		}
		return b.append(')').toString();
	}

	/** A float attribute the way TrakEM2 writes it (Java's Double.toString, e.g. "2048.0"). */
	public static String number(final double v) {
		return Double.toString(v);
	}

	/** name="value" with the value escaped. */
	public static String attribute(final String name, final String value) {
		return name + "=\"" + escapeAttribute(value) + "\"";
	}

	/**
	 * The text in the given encoding, with every character the encoding cannot hold (a kanji file name in an
	 * ISO-8859-1 project) written as a numeric character reference ({@code &#28450;}) instead of '?'.
	 * Such characters occur only in attribute values and text, where XML decodes the reference.
	 */
	public static byte[] encode(final String text, final java.nio.charset.Charset charset) {
		final java.nio.charset.CharsetEncoder enc = charset.newEncoder();
		if (enc.canEncode(text)) return text.getBytes(charset);
		final StringBuilder b = new StringBuilder(text.length() + 64);
		for (int i = 0; i < text.length();) {
			final int cp = text.codePointAt(i);
			final int n = Character.charCount(cp);
			final CharSequence ch = text.subSequence(i, i + n);
			if (enc.canEncode(ch)) b.append(ch);
			else b.append("&#").append(cp).append(';');
			i += n;
		}
		return b.toString().getBytes(charset);
	}
}
