package org.overlaplens.io;

import java.nio.file.Path;
import java.util.Map;

import org.overlaplens.OverlapLensException;
import org.overlaplens.synth.MontageTruth;
import org.overlaplens.util.Encoder;
import org.overlaplens.util.Json;

/** truth.json of a synthetic montage ({@link MontageTruth#toJson} and {@link MontageTruth#fromJson}), with one-line errors naming the file. */
public final class TruthFile {

	private TruthFile() {}

	public static Encoder encode(final MontageTruth truth) {
		return Encoder.utf8(Json.write(truth.toJson()));
	}

	public static MontageTruth read(final Path file) {
		final Object root = Json.read(file);
		if (!(root instanceof Map)) throw OverlapLensException.inFile(file, "truth.json must hold a JSON object");
		@SuppressWarnings("unchecked")
		final Map<String, Object> m = (Map<String, Object>) root;
		return MontageTruth.fromJson(m, file);
	}
}
