package org.overlaplens.util;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.Charset;
import java.nio.charset.StandardCharsets;

/**
 * One output file's content, written to the stream it is handed: what every file format, figure and project
 * writer returns. Encoders never see a path to write to; only {@link AtomicFiles#write} (a single output file)
 * and the output folder of estimate, fit and --all-layers (pipeline.OutputFolder) open files for writing,
 * so every output is staged beside its place and moved there whole.
 */
@FunctionalInterface
public interface Encoder {

	void writeTo(OutputStream out) throws IOException;

	/** Bytes made already (a PNG encoded once for its file and the report page). */
	static Encoder of(final byte[] bytes) {
		return out -> out.write(bytes);
	}

	/** Text in UTF-8. */
	static Encoder utf8(final String text) {
		return of(text, StandardCharsets.UTF_8);
	}

	static Encoder of(final String text, final Charset charset) {
		return out -> out.write(text.getBytes(charset));
	}
}
