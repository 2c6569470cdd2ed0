package org.overlaplens.image;

import java.nio.file.Files;
import java.nio.file.Path;

import org.overlaplens.OverlapLensException;
import org.overlaplens.sift.PixelSource;

import ij.ImagePlus;
import ij.io.Opener;
import ij.process.ByteProcessor;
import ij.process.FloatProcessor;
import ij.process.ImageProcessor;
import ij.process.ShortProcessor;

/**
 * Adapts ImageJ images to {@link PixelSource}, so SIFT copies only the rows of a region it needs.
 * Intensities map to SIFT's [0,1] scale by bit depth for 8-bit (0..255) and by the slice's minimum and
 * maximum for 16- and 32-bit (cameras rarely fill 16 bits); the whole slice defines the range, so a
 * region sees the same contrast thresholds as the whole image. RGB is refused: colour-to-grey weights
 * are arbitrary and TEM tiles are grey.
 */
public final class ImageRegions {

	private ImageRegions() {}

	/** Opens an image file (anything ImageJ reads) and gives slice {@code slice} (1-based) as a source. */
	public static PixelSource open(final Path file, final int slice) {
		return source(openImage(file), slice, file);
	}

	/**
	 * An image file through ImageJ, with one-line errors; a TIFF whose IFD chain runs past the file or loops
	 * is refused first, since ImageJ's decoder never returns on it.
	 */
	public static ImagePlus openImage(final Path file) {
		if (!Files.isRegularFile(file)) throw OverlapLensException.inFile(file, "no such file");
		TiffIfdChain.check(file);
		// ImageJ reads a cut-off strip TIFF with the missing rows black; the strip reader refuses it (as estimate)
		final TiffStripReader strips = TiffStripReader.open(file);
		if (strips != null) strips.close();
		final ImagePlus imp;
		try {
			imp = new Opener().openImage(file.toAbsolutePath().toString());
		}
		catch (final RuntimeException e) {
			throw OverlapLensException.inFile(file, "cannot read the image: " + e);
		}
		if (imp == null) throw OverlapLensException.inFile(file, "not an image ImageJ can read");
		return imp;
	}

	/**
	 * Slice {@code slice} (1-based) of a stack file, decoding only that page where ImageJ can (multi-page TIFF):
	 * a project of stack slices must not decode the whole stack once per patch.
	 */
	public static PixelSource openSlice(final Path file, final int slice) {
		if (!Files.isRegularFile(file)) throw OverlapLensException.inFile(file, "no such file");
		TiffIfdChain.check(file);
		ImagePlus page = null;
		try {
			page = new Opener().openImage(file.toAbsolutePath().toString(), slice);
		}
		catch (final RuntimeException e) {
			page = null; // not a multi-page TIFF: read it whole below, which also says what is wrong
		}
		if (page != null && page.getStackSize() == 1) return source(page, 1, file);
		return open(file, slice);
	}

	/** Slice {@code slice} (1-based) of an open image; {@code name} names it in error messages. */
	public static PixelSource source(final ImagePlus imp, final int slice, final Object name) {
		final int n = imp.getStackSize();
		if (slice < 1 || slice > n)
			throw OverlapLensException.inFile(name, "slice " + slice + " requested, the image has " + n);
		if (imp.getType() == ImagePlus.COLOR_RGB || imp.getType() == ImagePlus.COLOR_256)
			throw OverlapLensException.inFile(name, "is a colour image; SIFT needs 8-, 16- or 32-bit grey " +
				"(convert it, e.g. Image > Type > 16-bit)");
		return source(imp.getStack().getProcessor(slice), name);
	}

	public static PixelSource source(final ImageProcessor ip, final Object name) {
		if (ip instanceof ByteProcessor) return new Bytes((byte[]) ip.getPixels(), ip.getWidth(), ip.getHeight());
		if (ip instanceof ShortProcessor) return new Shorts((short[]) ip.getPixels(), ip.getWidth(), ip.getHeight());
		if (ip instanceof FloatProcessor) return new Floats((float[]) ip.getPixels(), ip.getWidth(), ip.getHeight());
		throw OverlapLensException.inFile(name, "is a colour image; SIFT needs 8-, 16- or 32-bit grey");
	}

	private abstract static class Base implements PixelSource {

		final int width, height;
		double black, white;

		Base(final int width, final int height) {
			this.width = width;
			this.height = height;
		}

		void range(final double min, final double max) {
			black = min;
			white = max > min ? max : min + 1;
		}

		@Override
		public int width() {
			return width;
		}

		@Override
		public int height() {
			return height;
		}

		@Override
		public double black() {
			return black;
		}

		@Override
		public double white() {
			return white;
		}
	}

	/**
	 * The intensity range a source maps to [0,1] replaced by a given one (a patch's display range); masked
	 * pixels of a float image then read as that black. The source must come from this class.
	 */
	static PixelSource withRange(final PixelSource decoded, final double black, final double white) {
		((Base) decoded).range(black, white);
		return decoded;
	}

	/**
	 * Not-a-number and infinities (masked pixels: a camera's dead area, holes of a stitched float image)
	 * read as {@code fill}, the source's black; every reader of float pixels goes through here, so a tile
	 * gives the same pixels however it is read.
	 */
	static void maskNonFinite(final float[] dst, final int off, final int w, final float fill) {
		for (int i = off; i < off + w; i++) if (!Float.isFinite(dst[i])) dst[i] = fill;
	}

	/** Widens range ({min, max}) to the finite values of p[from, to): the range of a float image. */
	static float[] finiteRange(final float[] p, final int from, final int to, final float[] range) {
		for (int i = from; i < to; i++) {
			final float v = p[i];
			if (!Float.isFinite(v)) continue;
			if (v < range[0]) range[0] = v;
			if (v > range[1]) range[1] = v;
		}
		return range;
	}

	private static final class Bytes extends Base {

		private final byte[] p;

		Bytes(final byte[] p, final int w, final int h) {
			super(w, h);
			this.p = p;
			range(0, 255);
		}

		@Override
		public void readRow(final int y, final int x0, final int w, final float[] dst, final int off) {
			for (int i = 0, s = y * width + x0; i < w; i++)
				dst[off + i] = p[s + i] & 0xff;
		}
	}

	private static final class Shorts extends Base {

		private final short[] p;

		Shorts(final short[] p, final int w, final int h) {
			super(w, h);
			this.p = p;
			int min = 65535, max = 0;
			for (final short v : p) {
				final int u = v & 0xffff;
				if (u < min) min = u;
				if (u > max) max = u;
			}
			range(min, max);
		}

		@Override
		public void readRow(final int y, final int x0, final int w, final float[] dst, final int off) {
			for (int i = 0, s = y * width + x0; i < w; i++)
				dst[off + i] = p[s + i] & 0xffff;
		}
	}

	private static final class Floats extends Base {

		private final float[] p;

		Floats(final float[] p, final int w, final int h) {
			super(w, h);
			this.p = p;
			final float[] r = finiteRange(p, 0, p.length, new float[] { Float.POSITIVE_INFINITY,
				Float.NEGATIVE_INFINITY });
			if (r[0] > r[1]) r[0] = r[1] = 0; // no finite pixel
			range(r[0], r[1]);
		}

		@Override
		public void readRow(final int y, final int x0, final int w, final float[] dst, final int off) {
			System.arraycopy(p, y * width + x0, dst, off, w);
			maskNonFinite(dst, off, w, (float) black);
		}
	}
}
