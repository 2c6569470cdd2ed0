package org.overlaplens.image;


import java.nio.file.Files;
import java.nio.file.Path;

import org.overlaplens.OverlapLensException;
import org.overlaplens.util.Encoder;

import ij.ImagePlus;
import ij.process.ImageProcessor;

/**
 * An 8- or 16-bit grey tile read by rows, for resampling: uncompressed strip TIFFs straight from the file
 * ({@link TiffStripReader}, so only the rows asked for are decoded), anything else through ImageJ (decoded whole:
 * compressed or non-TIFF images cannot be read by rows). 32-bit, RGB and stacks are refused, as the output keeps
 * the input's bit depth in a baseline TIFF.
 */
public final class GreyTileImage implements AutoCloseable {

	public final Path file;
	public final int width, height, bitDepth;
	private final TiffStripReader tiff;
	private final ImageProcessor ip;

	private GreyTileImage(final Path file, final int width, final int height, final int bitDepth,
		final TiffStripReader tiff, final ImageProcessor ip)
	{
		this.file = file;
		this.width = width;
		this.height = height;
		this.bitDepth = bitDepth;
		this.tiff = tiff;
		this.ip = ip;
	}

	public static GreyTileImage open(final Path file) {
		if (!Files.isRegularFile(file)) throw OverlapLensException.inFile(file, "no such image file");
		final TiffStripReader t = TiffStripReader.open(file);
		if (t != null) {
			if (t.bitsPerSample != 8 && t.bitsPerSample != 16) {
				t.close();
				throw OverlapLensException.inFile(file, "is a " + t.bitsPerSample + "-bit image; undistort writes 8- and " +
					"16-bit tiles (convert it in Fiji, Image > Type)");
			}
			return new GreyTileImage(file, t.width, t.height, t.bitsPerSample, t, null);
		}
		final ImagePlus imp = ImageRegions.openImage(file);
		if (imp.getStackSize() != 1) throw OverlapLensException.inFile(file, "is a stack of " + imp.getStackSize() +
			" slices; undistort reads single images");
		final int bits = imp.getBitDepth();
		if (bits != 8 && bits != 16) throw OverlapLensException.inFile(file, "is a " + (bits == 24 ? "RGB" : bits + "-bit") +
			" image; undistort writes 8- and 16-bit grey tiles (convert it in Fiji, Image > Type)");
		return new GreyTileImage(file, imp.getWidth(), imp.getHeight(), bits, null, imp.getProcessor());
	}

	/** Rows [y0, y0 + rows) into dst (width per row). */
	public void readRows(final int y0, final int rows, final float[] dst) {
		if (rows <= 0) return;
		if (tiff != null) {
			tiff.read(0, y0, width, rows, dst);
			return;
		}
		for (int r = 0; r < rows; r++) for (int x = 0; x < width; x++) dst[r * width + x] = ip.getf(x, y0 + r);
	}

	@Override
	public void close() {
		if (tiff != null) tiff.close();
	}

	/** Writes an 8/16-bit TIFF strip by strip: {@code strips} fills rows [y0, y0 + n) of the buffer it is given. */
	public interface Strips {
		void fill(int y0, int rows, short[] pixels);
	}

	/** The TIFF, written strip by strip to the stream the caller's writer hands it. */
	public static Encoder tiff(final int width, final int height, final int bitDepth, final int rowsPerStrip,
		final Strips strips)
	{
		return out -> {
			final TiffStripWriter w = new TiffStripWriter(out, width, height, bitDepth, rowsPerStrip);
			final short[] buf = new short[Math.min(rowsPerStrip, height) * width];
			for (int y = 0; y < height; y += rowsPerStrip) {
				final int n = Math.min(rowsPerStrip, height - y);
				strips.fill(y, n, buf);
				w.strip(y, n, buf);
			}
			w.finish();
		};
	}

}
