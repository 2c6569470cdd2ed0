package org.overlaplens.trakem2;

import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;

/**
 * TrakEM2 project ids ("unuid", three dot-separated numbers) naming the project's mipmap and CT folders.
 * Ours are derived from a content key (SHA-256), so the same input always yields the same output file,
 * while a different correction yields a different id and thus a fresh mipmaps folder.
 */
final class Unuid {

	private Unuid() {}

	static String fromKey(final String key) {
		final byte[] h;
		try {
			h = MessageDigest.getInstance("SHA-256").digest(key.getBytes(StandardCharsets.UTF_8));
		}
		catch (final NoSuchAlgorithmException e) {
			throw new IllegalStateException(e);
		}
		// Same shape as TrakEM2's: a 13-digit number (like epoch millis), then two positive ints.
		final long a = 1000000000000L + (Math.floorMod(readLong(h, 0), 9000000000000L));
		final long b = readLong(h, 8) & 0x7fffffffL;
		final long c = readLong(h, 16) & 0x7fffffffL;
		return a + "." + b + "." + c;
	}

	/** The mipmaps folder TrakEM2 uses for a project id (relative to the storage folder). */
	static String mipmapsFolder(final String unuid) {
		return "trakem2." + unuid + "/trakem2.mipmaps/";
	}

	private static long readLong(final byte[] h, final int off) {
		long v = 0;
		for (int i = 0; i < 8; i++) v = (v << 8) | (h[off + i] & 0xff);
		return v;
	}
}
