package org.overlaplens.pipeline;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.channels.FileLock;
import java.nio.channels.OverlappingFileLockException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;

import org.overlaplens.OverlapLensException;
import org.overlaplens.util.AtomicFiles;

/**
 * One run at a time in an output folder: an operating-system lock on {@value #NAME} in the folder, which
 * holds the pid of the run that has it. The system releases the lock when the process ends, however it ends
 * (kill -9 too), so a lock left by a killed run is simply taken over; a second run while the first is alive
 * (another process, or another command in the same Fiji) is refused in one line naming the folder and that pid.
 * The run deletes the file before it releases the lock, so a folder holds it only while a run is under way (or
 * after a kill); a run that opened the file just before it was deleted finds, once it has the lock, that the
 * name no longer leads to the file it locked, and starts again. POSIX drops a process's lock when it closes any
 * descriptor of the file, so this JVM never opens a lock file it holds: its own runs are checked in {@link #HELD}.
 */
final class OutputLock implements AutoCloseable {

	static final String NAME = ".overlaplens-lock";

	private final Path file;
	private final FileChannel channel;
	private final FileLock lock;

	private OutputLock(final Path file, final FileChannel channel, final FileLock lock) {
		this.file = file;
		this.channel = channel;
		this.lock = lock;
	}

	/** Takes the lock of the (existing) folder {@code dir}, or refuses naming the run that holds it. */
	static OutputLock take(final Path dir, final String command) {
		for (int attempt = 0;; attempt++) {
			final OutputLock l = tryTake(dir, command);
			if (l != null) return l;
			if (attempt == 100) throw OverlapLensException.inFile(dir, "cannot lock the output folder: its lock file " +
				"keeps changing");
		}
	}

	/** The lock, or null when the file was replaced while this run locked it (try again). */
	private static synchronized OutputLock tryTake(final Path dir, final String command) {
		final Path file = dir.resolve(NAME);
		final Path key = file.toAbsolutePath().normalize();
		if (HELD.contains(key)) throw refusal(dir, String.valueOf(ProcessHandle.current().pid()), command);
		final FileChannel ch;
		final Object opened;
		try {
			ch = FileChannel.open(file, StandardOpenOption.CREATE, StandardOpenOption.READ, StandardOpenOption.WRITE);
			opened = fileKey(file);
		}
		catch (final IOException e) {
			throw OverlapLensException.inFile(dir, "cannot lock the output folder: " + AtomicFiles.describe(e));
		}
		FileLock l = null;
		try {
			try {
				l = ch.tryLock();
			}
			catch (final OverlappingFileLockException sameProcess) {
				l = null;
			}
			if (l == null) throw refusal(dir, holder(ch), command);
			// the run before deleted the file after this one opened it: what it locked is nobody's
			final Object now;
			try {
				now = fileKey(file);
			}
			catch (final java.nio.file.NoSuchFileException gone) {
				l.release();
				ch.close();
				return null;
			}
			if (opened != null && !opened.equals(now)) {
				l.release();
				ch.close();
				return null;
			}
			final String me = ProcessHandle.current().pid() + "\n";
			ch.truncate(0);
			ch.write(ByteBuffer.wrap(me.getBytes(StandardCharsets.US_ASCII)), 0);
			ch.force(false);
			HELD.add(key);
			return new OutputLock(file, ch, l);
		}
		catch (final IOException e) {
			closeQuietly(ch);
			throw OverlapLensException.inFile(dir, "cannot lock the output folder: " + AtomicFiles.describe(e));
		}
		catch (final RuntimeException e) {
			closeQuietly(ch);
			throw e;
		}
	}

	/** Lock files this JVM holds (absolute, normalised). */
	private static final java.util.Set<Path> HELD = java.util.concurrent.ConcurrentHashMap.newKeySet();

	private static OverlapLensException refusal(final Path dir, final String pid, final String command) {
		return OverlapLensException.inFile(dir, "another overlap-lens run (" + (pid.isEmpty() ? "pid unknown" : "pid " +
			pid) + ") is writing into this folder; wait for it to end or choose another --out for this " + command);
	}

	/** The file's identity (device and inode where the system has them), from stat: no descriptor opened. */
	private static Object fileKey(final Path file) throws IOException {
		return Files.readAttributes(file, java.nio.file.attribute.BasicFileAttributes.class).fileKey();
	}

	/** The pid in the lock file another process holds ("" if none yet), read through our own channel. */
	private static String holder(final FileChannel ch) {
		try {
			final ByteBuffer b = ByteBuffer.allocate(32);
			ch.read(b, 0);
			return new String(b.array(), 0, b.position(), StandardCharsets.US_ASCII).trim();
		}
		catch (final IOException e) {
			return "";
		}
	}

	/** Deletes the file (still holding the lock) and releases the lock. */
	@Override
	public void close() {
		try {
			Files.deleteIfExists(file);
		}
		catch (final IOException ignored) {
			// it stays; the released lock is what counts, and the next run takes it over
		}
		HELD.remove(file.toAbsolutePath().normalize());
		try {
			lock.release();
		}
		catch (final IOException ignored) {
			// closing the channel releases it too
		}
		closeQuietly(channel);
	}

	private static void closeQuietly(final FileChannel ch) {
		try {
			ch.close();
		}
		catch (final IOException ignored) {
			// nothing left to release
		}
	}
}
