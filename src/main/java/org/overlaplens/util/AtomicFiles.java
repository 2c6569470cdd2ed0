package org.overlaplens.util;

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
 * interrupted run never leaves a half-written file under the real name. Temporaries are named
 * {@code .<name>.overlaplens-<pid>.tmp}: recognisable as ours, and a killed run's leftovers (whose
 * process is gone) are removed by {@link #removeStaleTemporaries} on the next run in that folder.
 */
public final class AtomicFiles {

	private AtomicFiles() {}

	/** Writes {@code target} from what {@code content} writes to the stream it is handed. */
	public static void write(final Path target, final Encoder content) {
		final Path abs = target.toAbsolutePath();
		final Path dir = abs.getParent();
		Path tmp = null;
		if (!Files.isDirectory(dir)) createFolders(dir, "the folder of " + target.getFileName());
		try {
			tmp = temporary(abs);
			// outputs are ordinary files others may read, whatever the umask gave the temporary
			if (Files.getFileStore(tmp).supportsFileAttributeView("posix")) Files.setPosixFilePermissions(tmp,
				java.nio.file.attribute.PosixFilePermissions.fromString("rw-r--r--"));
			try (OutputStream out = new java.io.BufferedOutputStream(Files.newOutputStream(tmp), 1 << 16)) {
				content.writeTo(out);
			}
			moveIntoPlace(tmp, target);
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

	/** Suffix of every temporary file of this process. */
	private static final String MARK = ".overlaplens-";

	/** A fresh temporary beside {@code target}: {@code .<name>.overlaplens-<pid>.tmp} (a counter if taken). */
	public static Path temporary(final Path target) throws IOException {
		final Path abs = target.toAbsolutePath();
		final String base = "." + abs.getFileName() + MARK + ProcessHandle.current().pid();
		for (int i = 0;; i++) {
			final Path p = abs.resolveSibling(base + (i == 0 ? "" : "-" + i) + ".tmp");
			try {
				return Files.createFile(p);
			}
			catch (final java.nio.file.FileAlreadyExistsException e) {
				if (i > 1000) throw e;
			}
		}
	}

	/**
	 * Deletes the temporaries ({@code .*.overlaplens-<pid>[-n].tmp}) that runs no longer alive left in
	 * {@code dir} (killed with -9, power loss); those of live processes (a parallel run) stay. Returns
	 * how many went.
	 */
	public static int removeStaleTemporaries(final Path dir) {
		int n = 0;
		if (!Files.isDirectory(dir)) return 0;
		try (java.nio.file.DirectoryStream<Path> ds = Files.newDirectoryStream(dir, ".*" + MARK + "*.tmp")) {
			for (final Path p : ds) {
				final long pid = pidOf(p.getFileName().toString());
				if (pid < 0 || pid == ProcessHandle.current().pid() || ProcessHandle.of(pid).map(ProcessHandle::isAlive)
					.orElse(false)) continue;
				try {
					if (Files.deleteIfExists(p)) n++;
				}
				catch (final IOException ignored) {
					// not ours to fight over; it stays harmless under its dot name
				}
			}
		}
		catch (final IOException ignored) {
			// an unreadable folder fails later with a proper message
		}
		return n;
	}

	/** The pid in {@code .<name>.overlaplens-<pid>[-n].tmp}, or -1 when the name is not one of ours. */
	static long pidOf(final String name) {
		final int at = name.lastIndexOf(MARK);
		if (!name.startsWith(".") || at < 0 || !name.endsWith(".tmp")) return -1;
		String digits = name.substring(at + MARK.length(), name.length() - 4);
		final int dash = digits.indexOf('-');
		if (dash >= 0) digits = digits.substring(0, dash);
		try {
			return Long.parseLong(digits);
		}
		catch (final NumberFormatException e) {
			return -1;
		}
	}

	/**
	 * Refuses an output file that exists already (unless {@code force}): a file the tool did not create is
	 * never replaced silently.
	 */
	public static void refuseExisting(final Path out, final boolean force) {
		// a folder first: --force would not help
		if (Files.isDirectory(out)) throw OverlapLensException.inFile(out, "is a folder; give a file name");
		if (!force && Files.exists(out, java.nio.file.LinkOption.NOFOLLOW_LINKS))
			throw OverlapLensException.inFile(out, "exists already; choose a new file or pass --force to replace it");
		refuseUncreatableFolder(out.toAbsolutePath().normalize().getParent(), "the folder of " + out.getFileName());
	}

	/** Moves a finished temporary into place (atomically where the file system can). */
	public static void moveIntoPlace(final Path tmp, final Path target) {
		try {
			try {
				Files.move(tmp, target, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
			}
			catch (final AtomicMoveNotSupportedException e) {
				Files.move(tmp, target, StandardCopyOption.REPLACE_EXISTING);
			}
		}
		catch (final IOException e) {
			throw OverlapLensException.inFile(target, "cannot write: " + describe(e));
		}
	}

	public static void writeString(final Path target, final String text) {
		writeString(target, text, StandardCharsets.UTF_8);
	}

	public static void writeString(final Path target, final String text, final Charset charset) {
		write(target, Encoder.of(text, charset));
	}

	public static void writeBytes(final Path target, final byte[] bytes) {
		write(target, Encoder.of(bytes));
	}

	/**
	 * Refuses an output path that is the input (also through a link or another spelling), before any work
	 * is done: "OUT: is the WHAT; write to a new file".
	 */
	public static void refuseInput(final Path input, final Path out, final String what) {
		if (sameFile(input, out)) throw OverlapLensException.inFile(out, "is the " + what + "; write to a new file");
	}

	/**
	 * Whether writing {@code out} would replace {@code input}: the same path in any spelling ({@code ../d/./x}),
	 * a hard or symbolic link to it, or a path through a linked folder.
	 */
	public static boolean sameFile(final Path input, final Path out) {
		final Path a = input.toAbsolutePath().normalize(), b = out.toAbsolutePath().normalize();
		try {
			if (a.equals(b)) return true;
			if (Files.exists(a) && Files.exists(b) && Files.isSameFile(a, b)) return true;
			if (Files.exists(a) && Files.isSymbolicLink(b) && b.toRealPath().equals(a.toRealPath())) return true;
			// out does not exist yet, but its folder may be a link to the input's folder
			final Path bp = b.getParent(), ap = a.getParent();
			return bp != null && ap != null && Files.isDirectory(bp) && Files.isDirectory(ap) && a.getFileName().equals(b
				.getFileName()) && Files.isSameFile(ap, bp);
		}
		catch (final IOException e) {
			throw OverlapLensException.inFile(out, "cannot check the output path: " + describe(e));
		}
	}

	/**
	 * Creates an output folder and its parents, or refuses with one line naming the folder and the real reason:
	 * the nearest existing ancestor is a file ("... exists and is not a folder"), or may not be written
	 * ("permission denied"); afterwards the folder itself must be writable.
	 *
	 * @param what what the folder is, for the message ("the output folder")
	 */
	public static void createFolders(final Path dir, final String what) {
		final Path abs = dir.toAbsolutePath().normalize();
		refuseUncreatableFolder(dir, what);
		try {
			Files.createDirectories(abs);
		}
		catch (final IOException e) {
			throw OverlapLensException.inFile(dir, "cannot create " + what + ": " + describe(e));
		}
		if (!Files.isWritable(abs)) throw OverlapLensException.inFile(dir, what + " is not writable: permission denied");
	}

	/**
	 * Creates {@code dir} and those of its parents that are missing, returning the folders it made (innermost
	 * last) so that a run that fails can remove them again ({@link #removeFolders}); refuses in one line
	 * ("cannot create WHAT: ...") naming the folder. Nothing for a null {@code dir}.
	 */
	public static java.util.List<Path> createMissingFolders(final Path dir, final String what) {
		final java.util.List<Path> created = new java.util.ArrayList<>();
		if (dir == null) return created;
		final Path abs = dir.toAbsolutePath().normalize();
		final java.util.List<Path> missing = new java.util.ArrayList<>();
		for (Path p = abs; p != null && !Files.exists(p); p = p.getParent()) missing.add(0, p);
		try {
			for (final Path p : missing) {
				Files.createDirectory(p);
				created.add(p);
			}
		}
		catch (final IOException e) {
			removeFolders(created);
			throw OverlapLensException.inFile(abs, "cannot create " + what + ": " + describe(e));
		}
		return created;
	}

	/** Removes folders made by {@link #createMissingFolders} (innermost first), each only if still empty. */
	public static void removeFolders(final java.util.List<Path> created) {
		for (int i = created.size() - 1; i >= 0; i--) try {
			Files.deleteIfExists(created.get(i));
		}
		catch (final IOException ignored) {
			// not empty any more: someone uses it
		}
	}

	/**
	 * Refuses, without creating anything, a folder that {@link #createFolders} could not make: its nearest
	 * existing ancestor is a file, or may not be written. A folder that exists passes.
	 */
	public static void refuseUncreatableFolder(final Path dir, final String what) {
		if (dir == null) return;
		final Path abs = dir.toAbsolutePath().normalize();
		Path existing = abs;
		while (existing != null && !Files.exists(existing)) existing = existing.getParent();
		if (existing != null && !Files.isDirectory(existing)) throw OverlapLensException.inFile(dir, "cannot create " +
			what + ": " + (existing.equals(abs) ? "it" : existing.toString()) + " exists and is not a folder");
		if (existing != null && !existing.equals(abs) && !Files.isWritable(existing)) throw OverlapLensException.inFile(
			dir, "cannot create " + what + ": permission denied (" + existing + " is not writable)");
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
