package org.overlaplens.trakem2;

import java.io.ByteArrayInputStream;
import java.io.EOFException;
import java.io.IOException;
import java.io.InputStream;
import java.nio.ByteBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.Charset;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Locale;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.zip.GZIPInputStream;
import java.util.zip.ZipException;

import org.overlaplens.OverlapLensException;
import org.overlaplens.util.AtomicFiles;

/** The bytes of a project file as text: gunzipped if need be, decoded in the charset it declares. */
final class ProjectFileText {

	private ProjectFileText() {}

	private static final Pattern ENCODING = Pattern.compile("^<\\?xml[^>]*encoding\\s*=\\s*[\"']([A-Za-z0-9._-]+)[\"']");

	static byte[] gunzip(final Path file, final byte[] raw) {
		try (InputStream in = new GZIPInputStream(new ByteArrayInputStream(raw))) {
			final java.io.ByteArrayOutputStream out = new java.io.ByteArrayOutputStream(raw.length * 8);
			final byte[] buf = new byte[1 << 16];
			for (int n; (n = in.read(buf)) > 0;) out.write(buf, 0, n);
			return out.toByteArray();
		}
		catch (final EOFException e) {
			throw OverlapLensException.inFile(file, "the gzip data is truncated");
		}
		catch (final ZipException e) {
			throw OverlapLensException.inFile(file, "the gzip data is corrupt (" + e.getMessage() + ")");
		}
		catch (final IOException e) {
			throw OverlapLensException.inFile(file, "cannot decompress: " + AtomicFiles.describe(e));
		}
	}

	/** The charset the XML declaration names (TrakEM2 writes ISO-8859-1); UTF-8 when none is declared. */
	static Charset charsetOf(final Path file, final byte[] bytes) {
		int off = 0;
		if (bytes.length >= 3 && (bytes[0] & 0xff) == 0xef && (bytes[1] & 0xff) == 0xbb && (bytes[2] & 0xff) == 0xbf)
			return StandardCharsets.UTF_8;
		if (bytes.length >= 2 && ((bytes[0] & 0xff) == 0xfe || (bytes[0] & 0xff) == 0xff) &&
			((bytes[1] & 0xff) == 0xff || (bytes[1] & 0xff) == 0xfe))
			throw OverlapLensException.inFile(file, "is UTF-16; TrakEM2 projects are ISO-8859-1 or UTF-8");
		final String head = new String(bytes, off, Math.min(bytes.length, 300), StandardCharsets.ISO_8859_1);
		final Matcher m = ENCODING.matcher(head);
		if (!m.find()) return StandardCharsets.UTF_8;
		final String name = m.group(1).toUpperCase(Locale.ROOT).replace('_', '-');
		switch (name) {
			case "ISO-8859-1":
			case "ISO8859-1":
			case "LATIN1":
			case "LATIN-1":
			case "US-ASCII":
			case "ASCII":
				// ASCII is decoded as ISO-8859-1 too: byte for byte, so an unchanged file round-trips exactly
				return StandardCharsets.ISO_8859_1;
			case "UTF-8":
			case "UTF8":
				return StandardCharsets.UTF_8;
			default:
				throw OverlapLensException.atLine(file, 1, "encoding '" + m.group(1) +
					"' is not supported (TrakEM2 writes ISO-8859-1; UTF-8 is read too)");
		}
	}

	static String decode(final Path file, final byte[] bytes, final Charset cs) {
		try {
			return cs.newDecoder().onMalformedInput(CodingErrorAction.REPORT)
				.onUnmappableCharacter(CodingErrorAction.REPORT).decode(ByteBuffer.wrap(bytes)).toString();
		}
		catch (final CharacterCodingException e) {
			// find the line of the first bad byte for the message
			int line = 1;
			final String lenient = new String(bytes, cs);
			final int bad = lenient.indexOf('\uFFFD');
			if (bad >= 0) line = XmlTextScanner.lineOf(lenient, bad);
			throw OverlapLensException.atLine(file, line, "is not valid " + cs.name() + " text (binary data?)");
		}
	}
}
