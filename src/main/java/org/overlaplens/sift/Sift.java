package org.overlaplens.sift;

import java.util.ArrayList;
import java.util.List;
import org.overlaplens.util.Parallel;

/**
 * Lowe's SIFT on plain float arrays: Gaussian scale space, DoG extrema with sub-pixel refinement,
 * orientation histograms (or upright) and 4 x 4 x 8 descriptors in OpenCV's units.
 * <p>
 * Features come back in source-image pixels (centre of pixel (0,0) at (0,0)), {@code scale} is the
 * blur sigma in source pixels, {@code orientation} is the dominant gradient direction in radians in
 * [-pi, pi), measured from +x towards +y (image rows grow downwards). Only the region of interest plus
 * {@link SiftParameters#roiMargin} pixels is read; only features in the region are kept. The output is
 * sorted by {@link FeatureOrder} and is the same for any thread count.
 */
public final class Sift {

	/** Region reads start on multiples of this, so octave grids match the whole image's (6 octaves). */
	static final int ALIGN = 32;

	/**
	 * -Doverlaplens.sift.profile=true prints the calling thread's CPU time per stage to stderr (with one
	 * thread that is all the work, and it is not inflated by other processes on a busy machine).
	 */
	private static final boolean PROFILE = Boolean.getBoolean("overlaplens.sift.profile");

	private Sift() {}

	private static long now() {
		return PROFILE ? java.lang.management.ManagementFactory.getThreadMXBean().getCurrentThreadCpuTime() : 0;
	}

	private static long lap(final String stage, final long since) {
		if (!PROFILE) return 0;
		final long now = now();
		if (PROFILE) System.err.printf("  sift %-22s %7.3f s%n", stage, (now - since) * 1e-9);
		return now;
	}

	public static List<Feature> extract(final float[] pixels, final int width, final int height, final Region roi,
		final SiftParameters params, final int threads)
	{
		return extract(new ArrayPixelSource(pixels, width, height), roi, params, threads);
	}

	/** Features of the whole image. */
	public static List<Feature> extract(final PixelSource source, final SiftParameters params, final int threads) {
		return extract(source, Region.whole(source), params, threads);
	}

	/**
	 * @param roi region inside the image (null for the whole image)
	 * @param threads worker threads (at least 1); the result does not depend on it
	 */
	public static List<Feature> extract(final PixelSource source, Region roi, final SiftParameters params,
		final int threads)
	{
		params.validate();
		if (roi == null) roi = Region.whole(source);
		final int iw = source.width(), ih = source.height();
		if (!roi.insideImage(iw, ih))
			throw new IllegalArgumentException("region " + roi + " is not inside the " + iw + " x " + ih + " image");
		final int m = params.roiMargin;
		final int ex0 = Math.max(0, Math.floorDiv(roi.x - m, ALIGN) * ALIGN);
		final int ey0 = Math.max(0, Math.floorDiv(roi.y - m, ALIGN) * ALIGN);
		final int ex1 = (int) Math.min(iw, (long) roi.x + roi.width + m);
		final int ey1 = (int) Math.min(ih, (long) roi.y + roi.height + m);
		int w = ex1 - ex0, h = ey1 - ey0;
		final List<Feature> features = new ArrayList<>();
		try (Parallel par = new Parallel(threads)) {
			long t = now();
			float[] base = read(source, ex0, ey0, w, h);
			t = lap("read", t);
			double pixelSize = 1, assumed = params.inputSigma;
			if (params.upsample) {
				base = ScaleSpaceInput.upsample(base, w, h);
				w *= 2;
				h *= 2;
				pixelSize = 0.5;
				assumed *= 2;
			}
			final double s0 = params.initialSigma;
			GaussianBlur.blur(base, base, GaussianBlur.scratch(w, h), w, h, Math.sqrt(Math.max(s0 * s0 - assumed * assumed,
				0.01)), par);
			t = lap("initial blur", t);
			for (int o = 0; base != null; o++) {
				final Octave oct = Octave.build(o, base, w, h, pixelSize, params, par);
				t = lap("octave " + o + " scale space", t);
				final boolean search = Math.max(w, h) <= params.maxOctaveSize;
				final List<Keypoint> kps = search ? ExtremaDetector.detect(oct, params, par) : new ArrayList<>();
				oct.releaseDog();
				base = oct.nextBase(params.steps, params.minOctaveSize);
				t = lap("octave " + o + " extrema (" + kps.size() + ")", t);
				describe(oct, kps, params, par, ex0, ey0, roi, features);
				t = lap("octave " + o + " descriptors", t);
				w /= 2;
				h /= 2;
				pixelSize *= 2;
			}
		}
		features.sort(FeatureOrder.INSTANCE);
		return features;
	}

	/**
	 * Mapped intensities are clamped to +-this (NaN reads as black): a 32-bit image or a display range from a
	 * project can map a pixel to an infinity, and one infinity makes every blur and DoG around it NaN.
	 */
	static final float INTENSITY_LIMIT = 1e6f;

	/** Reads the rectangle, mapped to [0,1] by the source's black and white (then clamped, see above). */
	private static float[] read(final PixelSource source, final int x0, final int y0, final int w, final int h)
	{
		final float[] out = new float[w * h];
		final float black = (float) source.black();
		final float scale = (float) (1 / (source.white() - source.black()));
		// One thread: sources need not be thread-safe (TIFF readers are not), and a strip reads in ~15 ms.
		for (int r = 0; r < h; r++) {
			final int off = r * w;
			source.readRow(y0 + r, x0, w, out, off);
			for (int i = off; i < off + w; i++) {
				final float v = (out[i] - black) * scale;
				out[i] = v != v ? 0 : Math.max(-INTENSITY_LIMIT, Math.min(INTENSITY_LIMIT, v));
			}
		}
		return out;
	}

	private static void describe(final Octave oct, final List<Keypoint> kps, final SiftParameters p,
		final Parallel par, final int ex0, final int ey0, final Region roi, final List<Feature> out)
	{
		if (kps.isEmpty()) return;
		final int w = oct.width, h = oct.height;
		// Level 0 and the top level are no longer needed: their arrays hold the gradients.
		final float[] mag = oct.gauss[0], ang = oct.gauss[p.steps + 2];
		oct.gauss[0] = null;
		oct.gauss[p.steps + 2] = null;
		for (int s = 1; s <= p.steps; s++) {
			final List<Keypoint> layer = new ArrayList<>();
			for (final Keypoint k : kps)
				if (k.layer == s) layer.add(k);
			if (layer.isEmpty()) continue;
			long t = now();
			final GradientField g = GradientField.of(oct.gauss[s], w, h, mag, ang, par);
			t = lap("  gradients level " + s, t);
			final List<List<Feature>> parts = par.map(layer.size(), 64, (from, to) -> {
				final OrientationHistogram oh = new OrientationHistogram();
				final DescriptorBuilder db = new DescriptorBuilder(p.fdSize, p.fdBins);
				final double[] ori = new double[OrientationHistogram.BINS];
				final List<Feature> fs = new ArrayList<>();
				for (int i = from; i < to; i++) {
					final Keypoint k = layer.get(i);
					final double x = ex0 + k.x * oct.pixelSize, y = ey0 + k.y * oct.pixelSize;
					if (!roi.containsPoint(x, y)) continue;
					int n = 1;
					if (p.upright) ori[0] = 0;
					else n = oh.assign(g, k, ori);
					for (int j = 0; j < n; j++)
						fs.add(new Feature(x, y, k.sigma * oct.pixelSize, ori[j], db.describe(g, k, ori[j])));
				}
				return fs;
			});
			for (final List<Feature> f : parts)
				out.addAll(f);
			lap("  descriptors level " + s, t);
		}
	}
}
