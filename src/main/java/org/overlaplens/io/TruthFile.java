package org.overlaplens.io;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;

import org.overlaplens.OverlapLensException;
import org.overlaplens.synth.MontageTruth;
import org.overlaplens.util.AtomicFiles;
import org.overlaplens.util.Json;

/** truth.json of a synthetic montage ({@link MontageTruth#toJson} and {@link MontageTruth#fromJson}), with one-line errors naming the file. */
public final class TruthFile {

	private TruthFile() {}

	public static void write(final Path file, final MontageTruth truth) {
		AtomicFiles.writeString(file, Json.write(truth.toJson()));
	}

	public static MontageTruth read(final Path file) {
		final String text;
		try {
			text = new String(Files.readAllBytes(file), StandardCharsets.UTF_8);
		}
		catch (final IOException e) {
			throw OverlapLensException.inFile(file, "cannot read: " + AtomicFiles.describe(e));
		}
		final Object root;
		try {
			root = Json.parse(text);
		}
		catch (final Json.ParseException e) {
			throw OverlapLensException.inFile(file, "not valid JSON: " + e.getMessage());
		}
		if (!(root instanceof Map)) throw OverlapLensException.inFile(file, "truth.json must hold a JSON object");
		@SuppressWarnings("unchecked")
		final Map<String, Object> m = (Map<String, Object>) root;
		return MontageTruth.fromJson(m, file);
	}
}
