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
 * The file stays (empty) when the run ends: deleting it would let a run that opened it just before lock a file
 * nobody else sees.
 */
final class OutputLock implements AutoCloseable {

	static final String NAME = ".overlaplens-lock";

	private final FileChannel channel;
	private final FileLock lock;

	private OutputLock(final FileChannel channel, final FileLock lock) {
		this.channel = channel;
		this.lock = lock;
	}

	/** Takes the lock of the (existing) folder {@code dir}, or refuses naming the run that holds it. */
	static OutputLock take(final Path dir, final String command) {
		final Path file = dir.resolve(NAME);
		final FileChannel ch;
		try {
			ch = FileChannel.open(file, StandardOpenOption.CREATE, StandardOpenOption.READ, StandardOpenOption.WRITE);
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
			if (l == null) {
				final String pid = holder(file);
				throw OverlapLensException.inFile(dir, "another overlap-lens run (" + (pid.isEmpty() ? "pid unknown" : "pid " +
					pid) + ") is writing into this folder; wait for it to end or choose another --out for this " + command);
			}
			final byte[] me = (ProcessHandle.current().pid() + "\n").getBytes(StandardCharsets.US_ASCII);
			ch.truncate(0);
			ch.write(ByteBuffer.wrap(me), 0);
			ch.force(false);
			return new OutputLock(ch, l);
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

	/** The pid the lock file names ("" if none yet). */
	private static String holder(final Path file) {
		try {
			return new String(Files.readAllBytes(file), StandardCharsets.US_ASCII).trim();
		}
		catch (final IOException e) {
			return "";
		}
	}

	/** Empties the file (no pid: nobody holds it) and releases the lock. */
	@Override
	public void close() {
		try {
			channel.truncate(0);
		}
		catch (final IOException ignored) {
			// the pid stays in the file; the released lock is what counts
		}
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
