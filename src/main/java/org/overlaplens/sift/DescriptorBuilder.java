package org.overlaplens.sift;

/**
 * Lowe's descriptor: fdSize x fdSize histograms of fdBins gradient directions (relative to the
 * keypoint's orientation) over a window of 3 sigma per histogram, trilinear interpolation, a Gaussian
 * weight of half the window. Output in OpenCV's units: clip at 0.2 of the L2 norm, rescale to norm
 * 512, round and saturate to 0..255. One instance per thread (it keeps scratch).
 */
final class DescriptorBuilder {

	static final double HIST_SIGMAS = 3;
	private static final double CLIP = 0.2, NORM = 512;

	private final int d, n;
	private final float[] hist;
	private final float[] desc;
	private float[] weight = new float[128];

	DescriptorBuilder(final int fdSize, final int fdBins) {
		d = fdSize;
		n = fdBins;
		hist = new float[(d + 2) * (d + 2) * (n + 2)];
		desc = new float[d * d * n];
	}

	byte[] describe(final GradientField g, final Keypoint k, double orientation) {
		if (!Double.isFinite(orientation) || !(k.sigma > 0) || Double.isInfinite(k.sigma))
			throw new IllegalArgumentException("keypoint orientation " + orientation + " or scale " + k.sigma +
				" is not finite");
		// Into [-pi, pi): the orientation bins below wrap by one turn at most.
		if (orientation < -Math.PI || orientation >= Math.PI)
			orientation -= 2 * Math.PI * Math.floor((orientation + Math.PI) / (2 * Math.PI));
		final double histWidth = HIST_SIGMAS * k.sigma;
		// capped at the field's diagonal before the int conversion (a huge sigma overflowed the int)
		final int radius = (int) Math.min(Math.round(histWidth * Math.sqrt(2) * (d + 1) * 0.5), Math.sqrt((double) g.width *
			g.width + (double) g.height * g.height));
		if (weight.length < radius + 1) weight = new float[2 * radius + 2];
		// Gaussian of sigma d/2 histogram widths; separable in pixel offsets because rotation keeps radii.
		final double s = 0.5 * d * histWidth;
		for (int i = 0; i <= radius; i++)
			weight[i] = (float) Math.exp(-0.5 * i * i / (s * s));
		java.util.Arrays.fill(hist, 0);
		final float cos = (float) (Math.cos(orientation) / histWidth), sin = (float) (Math.sin(orientation) / histWidth);
		final float half = d / 2f - 0.5f;
		final float binsPerRad = (float) (n / (2 * Math.PI));
		final float ori = (float) orientation;
		final int w = g.width, h = g.height, stride = n + 2, rowStride = (d + 2) * stride;
		final int y0 = Math.max(1, k.py - radius), y1 = Math.min(h - 2, k.py + radius);
		final int x0 = Math.max(1, k.px - radius), x1 = Math.min(w - 2, k.px + radius);
		if (orientation == 0) accumulateUpright(g, k, x0, x1, y0, y1, (float) (1 / histWidth), half, binsPerRad);
		else {
			for (int y = y0; y <= y1; y++) {
				final int i = y - k.py;
				final float wy = weight[Math.abs(i)];
				final int row = y * w;
				for (int x = x0; x <= x1; x++) {
					final int j = x - k.px;
					final float rbin = -j * sin + i * cos + half, cbin = j * cos + i * sin + half;
					if (!inWindow(rbin) || !inWindow(cbin)) continue;
					add(rbin, cbin, (g.angle[row + x] - ori) * binsPerRad, g.magnitude[row + x] * wy * weight[Math.abs(j)],
						stride, rowStride);
				}
			}
		}
		// Fold the circular orientation bins and drop the spatial padding.
		double norm2 = 0;
		for (int r = 0; r < d; r++)
			for (int c = 0; c < d; c++) {
				final int idx = (r + 1) * rowStride + (c + 1) * stride;
				hist[idx] += hist[idx + n];
				hist[idx + 1] += hist[idx + n + 1];
				for (int o = 0; o < n; o++) {
					final float v = hist[idx + o];
					desc[(r * d + c) * n + o] = v;
					norm2 += (double) v * v;
				}
			}
		final float clip = (float) (CLIP * Math.sqrt(norm2));
		norm2 = 0;
		for (int i = 0; i < desc.length; i++) {
			final float v = Math.min(desc[i], clip);
			desc[i] = v;
			norm2 += (double) v * v;
		}
		final double scale = NORM / Math.max(Math.sqrt(norm2), 1e-12);
		final byte[] out = new byte[desc.length];
		for (int i = 0; i < desc.length; i++) {
			final long q = Math.round(desc[i] * scale);
			out[i] = (byte) Math.max(0, Math.min(255, q));
		}
		return out;
	}

	private int[] col0 = new int[128];
	private float[] colFrac = new float[128], colWeight = new float[128];

	/**
	 * Without rotation the window is axis-aligned and a pixel's spatial bins depend on its row or its
	 * column only: tabulate the columns once per keypoint.
	 */
	private void accumulateUpright(final GradientField g, final Keypoint k, final int x0, final int x1, final int y0,
		final int y1, final float perPixel, final float half, final float binsPerRad)
	{
		final int stride = n + 2, rowStride = (d + 2) * stride, w = g.width;
		// Columns whose bin coordinate lies in (-1, d).
		// clamped in double: for a window wider than the field (perPixel -> 0) the bounds are +-infinity, and
		// their int conversion overflowed k.px + MAX_VALUE, which dropped every column
		final int xa = (int) Math.max(x0, Math.min(x1 + 1.0, k.px + Math.floor((-1 - half) / perPixel) + 1));
		final int xb = (int) Math.min(x1, Math.max(x0 - 1.0, k.px + Math.ceil((d - half) / perPixel) - 1));
		if (xb < xa) return;
		final int nc = xb - xa + 1;
		if (col0.length < nc) {
			col0 = new int[2 * nc];
			colFrac = new float[2 * nc];
			colWeight = new float[2 * nc];
		}
		int kept = 0;
		for (int x = xa; x <= xb; x++) {
			final int c = x - xa;
			final float cbin = (x - k.px) * perPixel + half;
			final int c0 = binFloor(cbin);
			col0[c] = inWindow(cbin) ? c0 : Integer.MIN_VALUE;
			colFrac[c] = cbin - c0;
			colWeight[c] = weight[Math.abs(x - k.px)];
			kept++;
		}
		if (kept == 0) return;
		final float[] mag = g.magnitude, ang = g.angle;
		for (int y = y0; y <= y1; y++) {
			final float rbin = (y - k.py) * perPixel + half;
			if (!inWindow(rbin)) continue;
			final int r0 = binFloor(rbin);
			final float fr = rbin - r0, wy = weight[Math.abs(y - k.py)];
			final int rowBase = (r0 + 1) * rowStride, row = y * w;
			for (int c = 0; c < nc; c++) {
				final int c0 = col0[c];
				if (c0 == Integer.MIN_VALUE) continue;
				final int x = xa + c;
				float obin = ang[row + x] * binsPerRad;
				if (obin < 0) obin += n;
				int o0 = (int) obin;
				if (o0 >= n) o0 = n - 1;
				final float fo = obin - o0, fc = colFrac[c];
				final float m = mag[row + x] * wy * colWeight[c];
				final float v1 = m * fr, v0 = m - v1;
				final float v11 = v1 * fc, v10 = v1 - v11, v01 = v0 * fc, v00 = v0 - v01;
				final float v111 = v11 * fo, v110 = v11 - v111, v101 = v10 * fo, v100 = v10 - v101;
				final float v011 = v01 * fo, v010 = v01 - v011, v001 = v00 * fo, v000 = v00 - v001;
				final int idx = rowBase + (c0 + 1) * stride + o0;
				hist[idx] += v000;
				hist[idx + 1] += v001;
				hist[idx + stride] += v010;
				hist[idx + stride + 1] += v011;
				hist[idx + rowStride] += v100;
				hist[idx + rowStride + 1] += v101;
				hist[idx + rowStride + stride] += v110;
				hist[idx + rowStride + stride + 1] += v111;
			}
		}
	}

	/** A spatial bin coordinate whose 2 x 2 neighbouring histograms lie in the padded array (false for NaN). */
	private boolean inWindow(final float bin) {
		return bin > -1 && bin < d;
	}

	/**
	 * The lower of the two spatial histograms a coordinate in (-1, d) spreads over: -1 .. d - 1. Exactly the
	 * floor: the former (int) (bin + 1) - 1 gave d for a bin a hair below d, as bin + 1 rounds up to d + 1 when
	 * it crosses a power of two (float spacing doubles there), and indexed past the padded histogram.
	 */
	static int binFloor(final float bin) {
		return (int) Math.floor(bin);
	}

	/** Trilinear interpolation of one weighted gradient into the padded histogram. */
	private void add(final float rbin, final float cbin, float obin, final float mag, final int stride,
		final int rowStride)
	{
		if (obin < 0) obin += n;
		if (obin < 0) obin += n;
		if (obin >= n) obin -= n;
		final int r0 = binFloor(rbin), c0 = binFloor(cbin);
		int o0 = (int) obin;
		if (o0 >= n) o0 = n - 1;
		final float fr = rbin - r0, fc = cbin - c0, fo = obin - o0;
		final float v1 = mag * fr, v0 = mag - v1;
		final float v11 = v1 * fc, v10 = v1 - v11, v01 = v0 * fc, v00 = v0 - v01;
		final float v111 = v11 * fo, v110 = v11 - v111, v101 = v10 * fo, v100 = v10 - v101;
		final float v011 = v01 * fo, v010 = v01 - v011, v001 = v00 * fo, v000 = v00 - v001;
		final int idx = (r0 + 1) * rowStride + (c0 + 1) * stride + o0;
		hist[idx] += v000;
		hist[idx + 1] += v001;
		hist[idx + stride] += v010;
		hist[idx + stride + 1] += v011;
		hist[idx + rowStride] += v100;
		hist[idx + rowStride + 1] += v101;
		hist[idx + rowStride + stride] += v110;
		hist[idx + rowStride + stride + 1] += v111;
	}
}
