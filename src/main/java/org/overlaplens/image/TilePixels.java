package org.overlaplens.image;

import java.nio.file.Files;
import java.nio.file.Path;

import org.overlaplens.OverlapLensException;
import org.overlaplens.sift.PixelSource;

/**
 * Opens a tile image for SIFT. Uncompressed strip TIFFs (what cameras and ImageJ write) are read strip-wise
 * through {@link TiffStripReader}, so only the overlap rectangles are ever decoded; anything else goes
 * through ImageJ ({@link ImageRegions}). The image must have the size the project says it has.
 */
public final class TilePixels {

	private TilePixels() {}

	/**
	 * @param slice 1-based stack slice, or 0 for a single image
	 * @param expectedWidth, expectedHeight the patch's o_width and o_height
	 * @param black, white intensity range mapped to SIFT's [0,1] (the patch's min and max, its display range
	 *          in TrakEM2); NaN = 0..255 for 8-bit, else the image's own range
	 */
	public static PixelSource open(final Path file, final int slice, final int expectedWidth,
		final int expectedHeight, final double black, final double white)
	{
		if (!Files.isRegularFile(file)) throw OverlapLensException.inFile(file, "no such image file");
		if (!Files.isReadable(file)) throw OverlapLensException.inFile(file, "cannot read the image (permission denied)");
		final PixelSource source;
		final TiffStripReader tiff = slice <= 1 ? TiffStripReader.open(file) : null;
		if (tiff != null) source = new Strips(tiff, black, white);
		else {
			// the project's display range, as for strip TIFFs, so the same tile gives the same features however
			// it was saved
			final PixelSource decoded = slice > 1 ? ImageRegions.openSlice(file, slice) : ImageRegions.open(file, 1);
			source = Double.isFinite(black) && Double.isFinite(white) && white > black ? ImageRegions.withRange(decoded,
				black, white) : decoded;
		}
		if (source.width() != expectedWidth || source.height() != expectedHeight) {
			if (tiff != null) tiff.close();
			throw OverlapLensException.inFile(file, "is " + source.width() + " x " + source.height() +
				" px but the project says o_width x o_height = " + expectedWidth + " x " + expectedHeight);
		}
		return source;
	}

	/** A strip TIFF as a PixelSource; one reader per tile, rows read on demand (thread-safe: positional reads). */
	private static final class Strips implements PixelSource, AutoCloseable {

		private final TiffStripReader tiff;
		private final double black, white;

		Strips(final TiffStripReader tiff, final double black, final double white) {
			this.tiff = tiff;
			final boolean given = Double.isFinite(black) && Double.isFinite(white) && white > black;
			if (given || tiff.bitsPerSample == 8) {
				this.black = given ? black : 0;
				this.white = given ? white : 255;
			}
			else {
				// No display range in the project: take the image's from every 32nd row (cameras rarely fill
				// 16 bits, and the contrast threshold is relative to this range).
				// Non-finite (masked) pixels are left out, as ImageJ's path leaves them out.
				final float[] row = new float[tiff.width];
				final float[] range = { Float.POSITIVE_INFINITY, Float.NEGATIVE_INFINITY };
				for (int y = 0; y < tiff.height; y += 32) {
					tiff.read(0, y, tiff.width, 1, row);
					ImageRegions.finiteRange(row, 0, row.length, range);
				}
				if (range[0] > range[1]) range[0] = range[1] = 0; // no finite pixel
				this.black = range[0];
				this.white = range[1] > range[0] ? range[1] : range[0] + 1;
			}
		}

		@Override
		public void close() {
			tiff.close();
		}

		@Override
		public int width() {
			return tiff.width;
		}

		@Override
		public int height() {
			return tiff.height;
		}

		@Override
		public void readRow(final int y, final int x0, final int w, final float[] dst, final int off) {
			if (off == 0 && dst.length == w) tiff.read(x0, y, w, 1, dst);
			else {
				final float[] row = new float[w];
				tiff.read(x0, y, w, 1, row);
				System.arraycopy(row, 0, dst, off, w);
			}
			if (tiff.bitsPerSample == 32) ImageRegions.maskNonFinite(dst, off, w, (float) black);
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
}
