package org.overlaplens.pipeline;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;

import org.overlaplens.OverlapLensException;
import org.overlaplens.util.AtomicFiles;

/**
 * SHA-256 of input files, so a report says exactly which data it was made from. Public for the Spark job, whose
 * executors hash the images they read.
 */
public final class Checksums {

	private Checksums() {}

	public static String sha256(final Path file) {
		final MessageDigest md;
		try {
			md = MessageDigest.getInstance("SHA-256");
		}
		catch (final NoSuchAlgorithmException e) {
			throw new IllegalStateException("every Java has SHA-256", e);
		}
		final byte[] buf = new byte[1 << 16];
		try (InputStream in = Files.newInputStream(file)) {
			for (int r; (r = in.read(buf)) > 0;) md.update(buf, 0, r);
		}
		catch (final IOException e) {
			throw OverlapLensException.inFile(file, "cannot read: " + AtomicFiles.describe(e));
		}
		final StringBuilder sb = new StringBuilder(64);
		for (final byte b : md.digest()) sb.append(String.format("%02x", b & 0xff));
		return sb.toString();
	}
}
