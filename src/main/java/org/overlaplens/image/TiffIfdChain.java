package org.overlaplens.image;

import org.overlaplens.util.AtomicFiles;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.HashSet;
import java.util.Set;

import org.overlaplens.OverlapLensException;

/**
 * Checks a classic TIFF's chain of image directories (IFDs) before ImageJ reads it: ImageJ's decoder (1.54p)
 * follows a next-IFD offset past the end of the file forever (it reads -1 there, which is another offset past
 * the end) and loops on a chain that returns to an earlier IFD. Every IFD must lie wholly inside the file and
 * none may repeat. Other files (not TIFF, BigTIFF) pass unchecked.
 */
final class TiffIfdChain {

	private TiffIfdChain() {}

	static void check(final Path file) {
		try (FileChannel ch = FileChannel.open(file, StandardOpenOption.READ)) {
			final long size = ch.size();
			final ByteBuffer head = read(ch, 0, 8);
			if (head == null) return;
			final byte b0 = head.get(0), b1 = head.get(1);
			final ByteOrder order;
			if (b0 == 'I' && b1 == 'I') order = ByteOrder.LITTLE_ENDIAN;
			else if (b0 == 'M' && b1 == 'M') order = ByteOrder.BIG_ENDIAN;
			else return;
			head.order(order);
			if (head.getShort(2) != 42) return; // BigTIFF (43) or not a TIFF
			long offset = head.getInt(4) & 0xffffffffL;
			final Set<Long> seen = new HashSet<>();
			while (offset != 0) {
				if (!seen.add(offset))
					throw OverlapLensException.inFile(file, "corrupt TIFF: its image directories loop (offset " + offset + ")");
				final ByteBuffer count = offset + 2 <= size ? read(ch, offset, 2) : null;
				if (count == null) throw pastEnd(file, offset, size);
				final long next = offset + 2 + 12L * (count.order(order).getShort(0) & 0xffff);
				final ByteBuffer link = next + 4 <= size ? read(ch, next, 4) : null;
				if (link == null) throw pastEnd(file, offset, size);
				offset = link.order(order).getInt(0) & 0xffffffffL;
			}
		}
		catch (final IOException e) {
			throw OverlapLensException.inFile(file, "cannot read the image: " + AtomicFiles.describe(e));
		}
	}

	private static OverlapLensException pastEnd(final Path file, final long offset, final long size) {
		return OverlapLensException.inFile(file, "corrupt or truncated TIFF: the image directory at byte " + offset +
			" runs past the end of the file (" + size + " bytes)");
	}

	/** n bytes at pos, or null where the file ends first. */
	private static ByteBuffer read(final FileChannel ch, final long pos, final int n) throws IOException {
		final ByteBuffer b = ByteBuffer.allocate(n);
		while (b.hasRemaining())
			if (ch.read(b, pos + b.position()) < 0) return null;
		return b;
	}
}
