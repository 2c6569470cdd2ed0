package org.overlaplens.image;

import java.io.IOException;
import java.io.OutputStream;

/**
 * A streaming writer of uncompressed baseline TIFF grey images (8 or 16 bit unsigned, little-endian,
 * one image, strips of a fixed number of rows). Unlike ImageJ's FileSaver it never holds the image:
 * the header, the one IFD and the strip tables are all known from the size, so they are written first
 * and the pixels follow strip by strip (a 12288 x 12288 16-bit tile needs one strip of memory).
 * ImageJ's Opener reads the result (see the test).
 */
public final class TiffStripWriter {

	private static final int ENTRIES = 11;

	private final OutputStream out;
	private final int width, height, bitDepth, rowsPerStrip;
	private int nextRow;
	private byte[] buffer = new byte[0];

	/** Writes the header and the image file directory; then call {@link #strip} for each strip in order. */
	public TiffStripWriter(final OutputStream out, final int width, final int height, final int bitDepth,
		final int rowsPerStrip) throws IOException
	{
		if (bitDepth != 8 && bitDepth != 16) throw new IllegalArgumentException("bit depth must be 8 or 16");
		if (width < 1 || height < 1 || rowsPerStrip < 1) throw new IllegalArgumentException("bad image size");
		final long bytes = (long) width * height * (bitDepth / 8);
		if (bytes > 0xFFFF_0000L) throw new IllegalArgumentException("image too large for a baseline TIFF");
		this.out = out;
		this.width = width;
		this.height = height;
		this.bitDepth = bitDepth;
		this.rowsPerStrip = Math.min(rowsPerStrip, height);
		writeHeader();
	}

	private void writeHeader() throws IOException {
		final int strips = (height + rowsPerStrip - 1) / rowsPerStrip;
		final int bytesPerPixel = bitDepth / 8;
		final int ifdSize = 2 + 12 * ENTRIES + 4;
		final int offsetsAt = 8 + ifdSize;
		final int countsAt = offsetsAt + 4 * strips;
		// with one strip its offset and byte count sit in the IFD entries, and there are no tables
		final int dataAt = strips == 1 ? offsetsAt : countsAt + 4 * strips;
		final Bytes b = new Bytes(dataAt);
		b.raw('I').raw('I').short16(42).int32(8);
		b.short16(ENTRIES);
		// entries in ascending tag order: tag, type (3 SHORT, 4 LONG), count, value or offset
		b.entry(254, 4, 1, 0); // NewSubfileType: full image
		b.entry(256, 4, 1, width);
		b.entry(257, 4, 1, height);
		b.entry(258, 3, 1, bitDepth);
		b.entry(259, 3, 1, 1); // no compression
		b.entry(262, 3, 1, 1); // BlackIsZero
		b.entry(273, 4, strips, strips == 1 ? dataAt : offsetsAt); // StripOffsets
		b.entry(277, 3, 1, 1); // SamplesPerPixel
		b.entry(278, 4, 1, rowsPerStrip);
		final long stripBytes = (long) rowsPerStrip * width * bytesPerPixel;
		final long lastBytes = (long) (height - (strips - 1) * rowsPerStrip) * width * bytesPerPixel;
		b.entry(279, 4, strips, strips == 1 ? lastBytes : countsAt); // StripByteCounts
		b.entry(339, 3, 1, 1); // SampleFormat: unsigned integer
		b.int32(0); // no next IFD
		if (strips > 1) {
			for (int s = 0; s < strips; s++) b.int32(dataAt + s * stripBytes);
			for (int s = 0; s < strips; s++) b.int32(s + 1 < strips ? stripBytes : lastBytes);
		}
		out.write(b.data, 0, b.size);
	}

	/**
	 * Writes the next {@code rows} rows (starting at row y0, which must follow the previous call);
	 * values are unsigned (0..255 for 8 bit).
	 */
	public void strip(final int y0, final int rows, final short[] pixels) throws IOException {
		if (y0 != nextRow || rows < 1 || y0 + rows > height || pixels.length < rows * width)
			throw new IllegalArgumentException("strips must come in order and fit the image");
		final int n = rows * width;
		final int bytes = n * (bitDepth / 8);
		if (buffer.length < bytes) buffer = new byte[bytes];
		if (bitDepth == 8) for (int i = 0; i < n; i++) buffer[i] = (byte) pixels[i];
		else for (int i = 0; i < n; i++) {
			buffer[2 * i] = (byte) pixels[i];
			buffer[2 * i + 1] = (byte) (pixels[i] >> 8);
		}
		out.write(buffer, 0, bytes);
		nextRow += rows;
	}

	/** Checks that every row was written (call before closing the stream). */
	public void finish() {
		if (nextRow != height) throw new IllegalStateException("only " + nextRow + " of " + height + " rows written");
	}

	/** A little-endian byte builder for the header. */
	private static final class Bytes {
		final byte[] data;
		int size;

		Bytes(final int capacity) {
			data = new byte[capacity];
		}

		Bytes raw(final int v) {
			data[size++] = (byte) v;
			return this;
		}

		Bytes short16(final int v) {
			return raw(v).raw(v >> 8);
		}

		Bytes int32(final long v) {
			return raw((int) v).raw((int) (v >> 8)).raw((int) (v >> 16)).raw((int) (v >> 24));
		}

		/** An IFD entry; a SHORT value sits in the first two bytes of the value field. */
		Bytes entry(final int tag, final int type, final int count, final long value) {
			short16(tag).short16(type).int32(count);
			if (type == 3 && count == 1) return short16((int) value).short16(0);
			return int32(value);
		}
	}
}
