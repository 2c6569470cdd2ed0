package org.overlaplens.image;

import org.overlaplens.util.AtomicFiles;

import java.io.IOException;
import java.io.RandomAccessFile;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.file.Path;

import org.overlaplens.OverlapLensException;

/**
 * Reads a rectangle of an uncompressed, single-channel, strip-organised TIFF (what ImageJ and the synthetic
 * generator write, and what most TEM cameras save) straight from the file, without decoding the rest of the
 * tile: a 1200 x 12288 overlap of a 12288 px tile costs 10% of the tile's bytes, not a whole float image.
 * Files it cannot read this way (compressed, tiled, RGB, multi-page) answer {@link #open} with null, and the
 * caller falls back to ImageJ.
 */
public final class TiffStripReader implements AutoCloseable {

	private final Path file;
	private final RandomAccessFile raf;
	private final FileChannel channel;
	private final ByteOrder order;
	public final int width, height, bitsPerSample;
	private final boolean floatSamples, signedSamples;
	private final long[] stripOffsets;
	private final int rowsPerStrip;

	private TiffStripReader(final Path file, final RandomAccessFile raf, final ByteOrder order, final int width,
		final int height, final int bits, final int sampleFormat, final long[] stripOffsets, final int rowsPerStrip)
	{
		this.file = file;
		this.raf = raf;
		this.channel = raf.getChannel();
		this.order = order;
		this.width = width;
		this.height = height;
		this.bitsPerSample = bits;
		this.floatSamples = sampleFormat == 3;
		this.signedSamples = sampleFormat == 2;
		this.stripOffsets = stripOffsets;
		this.rowsPerStrip = rowsPerStrip;
	}

	/** Opens the file for strip reading, or returns null if it is not a TIFF this reader handles. */
	public static TiffStripReader open(final Path file) {
		RandomAccessFile raf = null;
		try {
			raf = new RandomAccessFile(file.toFile(), "r");
			final TiffStripReader r = parse(file, raf);
			if (r == null) raf.close();
			return r;
		}
		catch (final IOException | RuntimeException e) {
			if (raf != null) try {
				raf.close();
			}
			catch (final IOException ignored) {
				// nothing more to do
			}
			if (e instanceof OverlapLensException) throw (OverlapLensException) e;
			return null;
		}
	}

	private static TiffStripReader parse(final Path file, final RandomAccessFile raf) throws IOException {
		if (raf.length() < 8) return null;
		final ByteBuffer head = read(raf, 0, 8, ByteOrder.BIG_ENDIAN);
		final int bom = head.getShort(0) & 0xffff;
		final ByteOrder order = bom == 0x4949 ? ByteOrder.LITTLE_ENDIAN : bom == 0x4d4d ? ByteOrder.BIG_ENDIAN : null;
		if (order == null) return null;
		head.order(order);
		if ((head.getShort(2) & 0xffff) != 42) return null;
		final long ifd = head.getInt(4) & 0xffffffffL;
		if (ifd + 2 > raf.length()) return null;
		final int n = read(raf, ifd, 2, order).getShort(0) & 0xffff;
		final ByteBuffer entries = read(raf, ifd + 2, 12 * n + 4, order);
		int width = -1, height = -1, bits = 1, compression = 1, spp = 1, sampleFormat = 1, planar = 1;
		int rowsPerStrip = Integer.MAX_VALUE;
		long[] offsets = null;
		boolean tiled = false;
		for (int i = 0; i < n; i++) {
			final int p = 12 * i;
			final int tag = entries.getShort(p) & 0xffff, type = entries.getShort(p + 2) & 0xffff;
			final long count = entries.getInt(p + 4) & 0xffffffffL;
			switch (tag) {
				case 256: width = (int) scalar(entries, p, type); break;
				case 257: height = (int) scalar(entries, p, type); break;
				case 258: bits = (int) scalar(entries, p, type); break;
				case 259: compression = (int) scalar(entries, p, type); break;
				case 277: spp = (int) scalar(entries, p, type); break;
				case 278: rowsPerStrip = (int) Math.min(Integer.MAX_VALUE, scalar(entries, p, type)); break;
				case 284: planar = (int) scalar(entries, p, type); break;
				case 339: sampleFormat = (int) scalar(entries, p, type); break;
				case 273: offsets = array(raf, entries, p, type, count, order); break;
				case 322: case 323: case 324: case 325: tiled = true; break;
				default: break;
			}
		}
		// A second page (stack) is read through ImageJ, which knows which slice is wanted.
		final boolean multiPage = (entries.getInt(12 * n) & 0xffffffffL) != 0;
		if (width <= 0 || height <= 0 || offsets == null || tiled || compression != 1 || spp != 1 || planar != 1 ||
			multiPage) return null;
		if (!(bits == 8 || bits == 16 || bits == 32 && sampleFormat == 3)) return null;
		if (rowsPerStrip <= 0 || rowsPerStrip > height) rowsPerStrip = height;
		final long strips = (height + (long) rowsPerStrip - 1) / rowsPerStrip;
		if (offsets.length != strips) return null;
		final long rowBytes = (long) width * (bits / 8);
		for (int s = 0; s < strips; s++) {
			final long rows = Math.min(rowsPerStrip, height - (long) s * rowsPerStrip);
			if (offsets[s] < 0) return null;
			// ImageJ would read such a file with the missing rows black: a cut-off copy must not pass as a tile
			if (offsets[s] + rows * rowBytes > raf.length()) throw OverlapLensException.inFile(file, "is truncated: " +
				"its pixels end at byte " + (offsets[s] + rows * rowBytes) + " but the file has " + raf.length() +
				" bytes (an incomplete copy?)");
		}
		return new TiffStripReader(file, raf, order, width, height, bits, sampleFormat, offsets, rowsPerStrip);
	}

	private static long scalar(final ByteBuffer b, final int p, final int type) {
		return type == 3 ? b.getShort(p + 8) & 0xffff : b.getInt(p + 8) & 0xffffffffL;
	}

	private static long[] array(final RandomAccessFile raf, final ByteBuffer b, final int p, final int type,
		final long count, final ByteOrder order) throws IOException
	{
		if (type != 3 && type != 4 || count <= 0 || count > 10_000_000) return null;
		final int size = type == 3 ? 2 : 4;
		final ByteBuffer values;
		if (count * size <= 4) values = (ByteBuffer) b.duplicate().order(order).position(p + 8);
		else {
			final long at = b.getInt(p + 8) & 0xffffffffL;
			if (at + count * size > raf.length()) return null;
			values = read(raf, at, (int) (count * size), order);
		}
		final long[] out = new long[(int) count];
		final int base = values.position();
		for (int i = 0; i < count; i++)
			out[i] = size == 2 ? values.getShort(base + 2 * i) & 0xffff : values.getInt(base + 4 * i) & 0xffffffffL;
		return out;
	}

	private static ByteBuffer read(final RandomAccessFile raf, final long at, final int n, final ByteOrder order)
		throws IOException
	{
		final ByteBuffer b = ByteBuffer.allocate(n).order(order);
		raf.getChannel().read(b, at);
		b.flip();
		if (b.remaining() < n) throw new IOException("short read");
		return b;
	}

	/** Reads pixels [x, x+w) x [y, y+h) into dst (row-major, w per row) as floats. */
	public void read(final int x, final int y, final int w, final int h, final float[] dst) {
		if (x < 0 || y < 0 || w < 0 || h < 0 || x + w > width || y + h > height)
			throw new IllegalArgumentException("region outside the image");
		final int bpp = bitsPerSample / 8;
		final ByteBuffer row = ByteBuffer.allocate(w * bpp).order(order);
		try {
			for (int r = 0; r < h; r++) {
				final int yy = y + r;
				final long at = stripOffsets[yy / rowsPerStrip] + ((long) (yy % rowsPerStrip) * width + x) * bpp;
				row.clear();
				while (row.hasRemaining()) {
					if (channel.read(row, at + row.position()) < 0) throw new IOException("unexpected end of file");
				}
				final int o = r * w;
				if (bpp == 1) for (int i = 0; i < w; i++) dst[o + i] = row.get(i) & 0xff;
				else if (bpp == 2) {
					if (signedSamples) for (int i = 0; i < w; i++) dst[o + i] = row.getShort(2 * i);
					else for (int i = 0; i < w; i++) dst[o + i] = row.getShort(2 * i) & 0xffff;
				}
				else for (int i = 0; i < w; i++) dst[o + i] = row.getFloat(4 * i);
			}
		}
		catch (final IOException e) {
			throw OverlapLensException.inFile(file, "cannot read pixels: " + AtomicFiles.describe(e));
		}
	}

	@Override
	public void close() {
		try {
			raf.close();
		}
		catch (final IOException ignored) {
			// read-only file: nothing to lose
		}
	}
}
