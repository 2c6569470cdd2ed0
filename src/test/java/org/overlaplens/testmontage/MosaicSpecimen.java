package org.overlaplens.testmontage;

import java.util.List;
import java.util.Random;

/**
 * The specimen of the test renderer: a plane covered by source images ({@link EmTextures}), each block
 * one image in one of its 8 mirror/rotation orientations, neighbouring blocks cross-faded over
 * {@link #BLEND} px (weights sin^2 / cos^2, renormalised so the contrast does not dip), so the plane has no
 * seam and no period (images smaller than 4 BLEND blend over a quarter of their size). It is baked into a raster over the montage's world extent and sampled with
 * {@link KeysBicubic}, so the specimen is a smooth function of world position: every tile that sees a
 * point sees the same value. Grey values are intensities, 0.5 + {@link #CONTRAST} x the normalised image.
 * <p>
 * Defects in world coordinates (the same in every tile that sees them): flat regions (resin, a hole),
 * saturated ones (beyond white) and periodic ones (a 2-D grating, as in a calibration grid).
 */
final class MosaicSpecimen {

	static final int BLEND = 96;
	static final double CONTRAST = 0.14;

	enum DefectKind { BLANK, SATURATED, PERIODIC }

	/** A rectangle of the world (or of one tile, see {@link MontageRenderer}) where the texture is replaced. */
	static final class Defect {
		final DefectKind kind;
		final double x, y, w, h, period;

		Defect(final DefectKind kind, final double x, final double y, final double w, final double h, final double period) {
			this.kind = kind;
			this.x = x;
			this.y = y;
			this.w = w;
			this.h = h;
			this.period = period;
		}

		boolean contains(final double px, final double py) {
			return px >= x && px < x + w && py >= y && py < y + h;
		}

		/** The defect's value at a point (world or tile pixels). */
		double value(final double px, final double py) {
			switch (kind) {
				case BLANK:
					return 0.55;
				case SATURATED:
					return 1.3;
				default:
					final double t = 2 * Math.PI / period;
					return 0.5 + 0.2 * (Math.sin(t * px) + Math.sin(t * py));
			}
		}
	}

	private final KeysBicubic raster;
	private final double x0, y0;

	/**
	 * @param x0 world position of raster pixel (0, 0)
	 * @param width raster size; the region [x0, x0 + width) x [y0, y0 + height) should cover every sample
	 *        (outside it the raster is mirrored, which is still smooth but repeats the texture)
	 * @param seed chooses the blocks' images, orientations and where in the mosaic the raster starts
	 */
	MosaicSpecimen(final EmTextures textures, final double x0, final double y0, final int width, final int height,
		final long seed, final List<Defect> defects)
	{
		this.x0 = x0;
		this.y0 = y0;
		final Random random = new Random(seed ^ 0x5A17E5L);
		// a blend zone wider than half a block would need three blocks at a point
		final int s = textures.size, pitch = s - Math.min(BLEND, s / 4);
		final int ox = random.nextInt(pitch), oy = random.nextInt(pitch);
		final int bx = (width + ox) / pitch + 2, by = (height + oy) / pitch + 2;
		final int[] image = new int[bx * by], orientation = new int[bx * by];
		for (int i = 0; i < image.length; i++) {
			image[i] = random.nextInt(textures.images.size());
			orientation[i] = random.nextInt(8);
		}
		final float[] px = new float[width * height];
		final double[] wx = new double[2], wy = new double[2];
		final int[] ix = new int[2], iy = new int[2];
		for (int y = 0; y < height; y++) {
			final int my = y + oy;
			final int nyb = blocks(my, pitch, s, iy, wy);
			for (int x = 0; x < width; x++) {
				final int mx = x + ox;
				final int nxb = blocks(mx, pitch, s, ix, wx);
				double sum = 0, w2 = 0;
				for (int b = 0; b < nyb; b++) for (int a = 0; a < nxb; a++) {
					final double w = wx[a] * wy[b];
					final int block = iy[b] * bx + ix[a];
					sum += w * texel(textures, image[block], orientation[block], mx - ix[a] * pitch, my - iy[b] * pitch);
					w2 += w * w;
				}
				double v = 0.5 + CONTRAST * sum / Math.sqrt(w2);
				final double wxp = x0 + x, wyp = y0 + y;
				for (final Defect d : defects) if (d.contains(wxp, wyp)) v = d.value(wxp, wyp);
				px[y * width + x] = (float) v;
			}
		}
		raster = new KeysBicubic(px, width, height);
	}

	/**
	 * The (one or two) blocks covering mosaic coordinate m, block i spanning [i pitch, i pitch + size), and
	 * their weights (sin^2 rising over the first BLEND px of a block, so the two weights sum to 1).
	 */
	private static int blocks(final int m, final int pitch, final int size, final int[] index, final double[] weight) {
		final int i = m / pitch, into = m - i * pitch;
		if (into >= size - pitch || i == 0) { // only block i (the first block has no left neighbour)
			index[0] = i;
			weight[0] = 1;
			return 1;
		}
		// inside the blend zone between block i - 1 (fading out) and block i (fading in)
		final double t = Math.sin(0.5 * Math.PI * (into + 0.5) / (size - pitch));
		index[0] = i - 1;
		weight[0] = 1 - t * t;
		index[1] = i;
		weight[1] = t * t;
		return 2;
	}

	/** Pixel (u, v) of image n under one of the 8 symmetries of the square. */
	private static float texel(final EmTextures t, final int n, final int orientation, int u, int v) {
		final int s = t.size;
		if ((orientation & 1) != 0) u = s - 1 - u;
		if ((orientation & 2) != 0) v = s - 1 - v;
		if ((orientation & 4) != 0) {
			final int tmp = u;
			u = v;
			v = tmp;
		}
		return t.images.get(n)[v * s + u];
	}

	/** The specimen's intensity at a world position (Keys bicubic between raster pixels). */
	double value(final double wx, final double wy) {
		return raster.sample(wx - x0, wy - y0);
	}
}
