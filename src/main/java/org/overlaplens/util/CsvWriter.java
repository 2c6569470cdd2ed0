package org.overlaplens.util;

import java.io.IOException;
import java.io.OutputStreamWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;

/**
 * The one CSV writer (matches.csv, features.csv and the analysis tables): a header line, then rows of
 * comma-separated fields, each line ending in '\n' on every platform, UTF-8, streamed as an {@link Encoder}
 * to the stream the output's writer ({@link AtomicFiles}, the output folder) hands it. Fields are written as given, without
 * quoting: ours are numbers, tile ids and fixed words. Doubles are {@link Double#toString} (exact round
 * trip); callers that want a shorter form pass text from {@link NumberText}.
 */
public final class CsvWriter {

	/** Writes the rows of one file. */
	public interface Rows {
		void writeTo(CsvWriter csv) throws IOException;
	}

	private final Writer out;
	private final StringBuilder row = new StringBuilder(256);
	private int fields;

	private CsvWriter(final Writer out) {
		this.out = out;
	}

	/** A CSV file: the header line, then what {@code rows} adds. */
	public static Encoder encode(final String header, final Rows rows) {
		return stream -> {
			final Writer w = new OutputStreamWriter(stream, StandardCharsets.UTF_8);
			w.write(header);
			w.write('\n');
			rows.writeTo(new CsvWriter(w));
			w.flush();
		};
	}

	public CsvWriter add(final String field) {
		if (fields++ > 0) row.append(',');
		row.append(field);
		return this;
	}

	public CsvWriter add(final double v) {
		if (fields++ > 0) row.append(',');
		row.append(v);
		return this;
	}

	public CsvWriter add(final long v) {
		if (fields++ > 0) row.append(',');
		row.append(v);
		return this;
	}

	public CsvWriter add(final boolean v) {
		if (fields++ > 0) row.append(',');
		row.append(v);
		return this;
	}

	/** Ends the current row. */
	public void endRow() throws IOException {
		row.append('\n');
		out.append(row);
		row.setLength(0);
		fields = 0;
	}
}
