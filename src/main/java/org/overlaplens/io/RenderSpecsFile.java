package org.overlaplens.io;

import org.overlaplens.util.Encoder;
import org.overlaplens.util.Json;

import org.overlaplens.util.AtomicFiles;

import java.io.IOException;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

import org.overlaplens.OverlapLensException;
import org.overlaplens.render.TileSpecCollection;

/** Reads and writes render tile-spec JSON files (UTF-8), with one-line errors naming the file. */
public final class RenderSpecsFile {

	private RenderSpecsFile() {}

	/** Whether these bytes are JSON rather than a TrakEM2 project: the first character (after a BOM) is { or [. */
	public static boolean isJson(final byte[] bytes) {
		int i = bytes.length >= 3 && (bytes[0] & 0xff) == 0xef && (bytes[1] & 0xff) == 0xbb && (bytes[2] & 0xff) == 0xbf ? 3 : 0;
		while (i < bytes.length && Character.isWhitespace(bytes[i])) i++;
		return i < bytes.length && (bytes[i] == '{' || bytes[i] == '[');
	}

	public static TileSpecCollection read(final Path file) {
		return parse(file, readBytes(file));
	}

	/** The file's bytes (a project or specs, told apart by {@link #isJson}), with a one-line error naming it. */
	public static byte[] readBytes(final Path file) {
		try {
			return Files.readAllBytes(file);
		}
		catch (final IOException e) {
			throw OverlapLensException.inFile(file, "cannot read: " + AtomicFiles.describe(e));
		}
	}

	public static TileSpecCollection parse(final Path file, final byte[] bytes) {
		String text;
		try {
			text = StandardCharsets.UTF_8.newDecoder().onMalformedInput(CodingErrorAction.REPORT)
				.onUnmappableCharacter(CodingErrorAction.REPORT).decode(java.nio.ByteBuffer.wrap(bytes)).toString();
		}
		catch (final CharacterCodingException e) {
			throw OverlapLensException.inFile(file, "is not UTF-8 text (render tile specs are JSON)");
		}
		if (text.startsWith("\uFEFF")) text = text.substring(1);
		final Object json;
		try {
			json = Json.parse(text);
		}
		catch (final Json.ParseException e) {
			throw OverlapLensException.inFile(file, "is not valid JSON: " + e.getMessage());
		}
		return TileSpecCollection.parse(json, file);
	}

	/** A render spec file: the JSON tree as util.Json writes it. */
	public static Encoder encode(final Object json) {
		return Encoder.utf8(Json.write(json));
	}
}
