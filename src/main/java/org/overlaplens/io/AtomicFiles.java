package org.overlaplens.io;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.Charset;
import java.nio.charset.StandardCharsets;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;

import org.overlaplens.OverlapLensException;

/**
 * Writes outputs to a temporary name beside the target and moves them into place, so a failed or
 * interrupted run never leaves a half-written file under the real name.
 */
public final class AtomicFiles {

	private AtomicFiles() {}

	/** Something that writes a whole file's content to a stream. */
	public interface Content {
		void writeTo(OutputStream out) throws IOException;
	}

	public static void write(final Path target, final Content content) {
		final Path abs = target.toAbsolutePath();
		final Path dir = abs.getParent();
		Path tmp = null;
		try {
			Files.createDirectories(dir);
			tmp = Files.createTempFile(dir, "." + abs.getFileName() + ".", ".tmp");
			// createTempFile makes the file private (0600); outputs are ordinary files others may read
			if (Files.getFileStore(tmp).supportsFileAttributeView("posix")) Files.setPosixFilePermissions(tmp,
				java.nio.file.attribute.PosixFilePermissions.fromString("rw-r--r--"));
			try (OutputStream out = new java.io.BufferedOutputStream(Files.newOutputStream(tmp), 1 << 16)) {
				content.writeTo(out);
			}
			try {
				Files.move(tmp, abs, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
			}
			catch (final AtomicMoveNotSupportedException e) {
				Files.move(tmp, abs, StandardCopyOption.REPLACE_EXISTING);
			}
			tmp = null;
		}
		catch (final IOException e) {
			throw OverlapLensException.inFile(target, "cannot write: " + describe(e));
		}
		finally {
			if (tmp != null) try {
				Files.deleteIfExists(tmp);
			}
			catch (final IOException ignored) {
				// best effort: the temporary name starts with a dot and ends in .tmp
			}
		}
	}

	public static void writeString(final Path target, final String text) {
		writeString(target, text, StandardCharsets.UTF_8);
	}

	public static void writeString(final Path target, final String text, final Charset charset) {
		write(target, out -> out.write(text.getBytes(charset)));
	}

	public static void writeBytes(final Path target, final byte[] bytes) {
		write(target, out -> out.write(bytes));
	}

	/**
	 * Refuses an output path that is the input (also through a link or another spelling), before any work
	 * is done: "OUT: is the WHAT; write to a new file".
	 */
	public static void refuseInput(final Path input, final Path out, final String what) {
		if (sameFile(input, out)) throw OverlapLensException.inFile(out, "is the " + what + "; write to a new file");
	}

	/** Whether writing {@code out} would replace {@code input} (the same path, a hard or symbolic link). */
	public static boolean sameFile(final Path input, final Path out) {
		final Path a = input.toAbsolutePath().normalize(), b = out.toAbsolutePath().normalize();
		try {
			if (a.equals(b)) return true;
			if (Files.exists(a) && Files.exists(b) && Files.isSameFile(a, b)) return true;
			return Files.exists(a) && Files.isSymbolicLink(b) && b.toRealPath().equals(a.toRealPath());
		}
		catch (final IOException e) {
			throw OverlapLensException.inFile(out, "cannot check the output path: " + describe(e));
		}
	}

	/** An IOException as a short phrase ("no such file", "permission denied", ...). */
	public static String describe(final IOException e) {
		if (e instanceof java.nio.file.NoSuchFileException) return "no such file or folder";
		if (e instanceof java.nio.file.AccessDeniedException) return "permission denied";
		if (e instanceof java.nio.file.FileAlreadyExistsException) return "a file is in the way";
		final String m = e.getMessage();
		return m == null ? e.getClass().getSimpleName() : m;
	}
}
