package org.overlaplens.sift;

/**
 * Grey pixels that SIFT reads one row segment at a time, so a large tile never has to become a full
 * float image: only the region being analysed is copied. {@link #black()} and {@link #white()} map
 * the intensities to SIFT's [0,1] scale, so that the contrast threshold means the same for 8-, 16- and
 * 32-bit images. SIFT calls {@link #readRow} from one thread only, each row of its region once.
 */
public interface PixelSource {

	int width();

	int height();

	/** Copies pixels (x0..x0+w-1, y) into dst[off..off+w-1]; the segment lies inside the image. */
	void readRow(int y, int x0, int w, float[] dst, int off);

	/** The intensity that maps to 0. */
	double black();

	/** The intensity that maps to 1 (must differ from {@link #black()}). */
	double white();
}
