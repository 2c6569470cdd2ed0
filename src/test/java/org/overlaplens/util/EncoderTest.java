package org.overlaplens.util;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;

import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;

import org.junit.jupiter.api.Test;

/** An output's content, written to the stream it is handed. */
class EncoderTest {

	private static byte[] bytes(final Encoder e) throws Exception {
		final ByteArrayOutputStream out = new ByteArrayOutputStream();
		e.writeTo(out);
		return out.toByteArray();
	}

	@Test
	void textAndBytesAreWrittenAsGiven() throws Exception {
		assertArrayEquals(new byte[] { 1, 2, 3 }, bytes(Encoder.of(new byte[] { 1, 2, 3 })));
		assertArrayEquals("\u00e9 px^-2\n".getBytes(StandardCharsets.UTF_8), bytes(Encoder.utf8("\u00e9 px^-2\n")));
		assertArrayEquals(new byte[] { (byte) 0xe9 }, bytes(Encoder.of("\u00e9", StandardCharsets.ISO_8859_1)));
	}
}
