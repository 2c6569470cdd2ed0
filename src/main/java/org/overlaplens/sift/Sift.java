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
		// --features mpicbg: every caller (estimate, features, the Spark job) reaches the chosen SIFT through here
		if (params.features == FeatureSource.MPICBG) return MpicbgSift.extract(source, roi, params);
		return extract(source, roi, params, threads, CHUNK);
	}

	/**
	 * The first octave (about three quarters of the memory and time: it has four times the pixels of the second)
	 * of a region longer than this along its longer side is built in chunks of this many pixels along that side
	 * (plus {@link #halo} on each cut side), the second octave's base put together from the chunks; the features
	 * are exactly those of the whole region at once. For an overlap strip of a 12288 px tile (~1430 x 12288 px)
	 * the first octave's ~11 float images then take ~140 MB instead of ~770 MB. -Doverlaplens.sift.chunk=N sets
	 * it (0: no chunks), for the memory benchmark's baseline.
	 */
	static final int CHUNK = Integer.getInteger("overlaplens.sift.chunk", 2048);

	/**
	 * Pixels of a first-octave chunk beyond its cut sides: the levels' blur support, plus the widest descriptor
	 * window (of the largest keypoint blur the octave holds) and a pixel for its gradients, plus the extremum
	 * refinement's moves and its neighbours, rounded up to {@link #ALIGN} so the second octave's grid stays the
	 * whole region's. A keypoint whose integer position is in the chunk proper then sees exactly the whole
	 * octave's values along its refinement path and in its orientation and descriptor windows.
	 */
	static int halo(final SiftParameters p) {
		final double sigmaMax = p.initialSigma * Math.pow(2, (p.steps + 0.5) / p.steps);
		final int descriptor = (int) Math.round(DescriptorBuilder.HIST_SIGMAS * sigmaMax * Math.sqrt(2) * (p.fdSize +
			1) * 0.5);
		final int orientation = (int) Math.round(OrientationHistogram.RADIUS_FACTOR * sigmaMax);
		final int need = Octave.blurSupport(p) + Math.max(descriptor, orientation) + 1 + ExtremaDetector.MAX_MOVES + 2;
		return (need + ALIGN - 1) / ALIGN * ALIGN;
	}

	/** @param chunk see {@link #CHUNK}; 0: the first octave in one piece */
	static List<Feature> extract(final PixelSource source, Region roi, final SiftParameters params, final int threads,
		final int chunk)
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
			int first = 0;
			final boolean alongX = w >= h;
			final int halo = halo(params);
			// chunk starts on multiples of ALIGN, as the halo: the next octave's grid stays the whole region's
			final int step = (chunk + ALIGN - 1) / ALIGN * ALIGN;
			if (chunk > 0 && (alongX ? w : h) > step + 2 * halo) {
				base = firstOctaveInChunks(base, w, h, alongX, step, halo, pixelSize, params, par, ex0, ey0, roi, features);
				first = 1;
				w /= 2;
				h /= 2;
				pixelSize *= 2;
				t = lap("octave 0 in chunks", t);
			}
			for (int o = first; base != null; o++) {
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
	 * The first octave chunk by chunk along its longer side (see {@link #CHUNK}): each chunk's keypoints whose
	 * integer position lies in the chunk proper are described, and the chunk proper's part of the next octave's
	 * base is copied out. Returns the second octave's base (null below minOctaveSize).
	 */
	private static float[] firstOctaveInChunks(final float[] base, final int w, final int h, final boolean alongX,
		final int chunk, final int halo, final double pixelSize, final SiftParameters params, final Parallel par,
		final int ex0, final int ey0, final Region roi, final List<Feature> features)
	{
		final int len = alongX ? w : h, nw = w / 2, nh = h / 2;
		final float[] next = Math.min(nw, nh) < params.minOctaveSize ? null : new float[nw * nh];
		// searched or not by the whole octave's size, as unchunked
		final boolean search = Math.max(w, h) <= params.maxOctaveSize;
		for (int c0 = 0; c0 < len; c0 += chunk) {
			final int c1 = Math.min(len, c0 + chunk), a0 = Math.max(0, c0 - halo), a1 = Math.min(len, c1 + halo);
			final int cw = alongX ? a1 - a0 : w, ch = alongX ? h : a1 - a0, ox = alongX ? a0 : 0, oy = alongX ? 0 : a0;
			final float[] part = new float[cw * ch];
			for (int y = 0; y < ch; y++)
				System.arraycopy(base, (y + oy) * w + ox, part, y * cw, cw);
			final Octave oct = Octave.build(0, part, cw, ch, ox, oy, pixelSize, params, par);
			final List<Keypoint> kps = new ArrayList<>();
			if (search) for (final Keypoint k : ExtremaDetector.detect(oct, params, par)) {
				final int at = alongX ? k.px + ox : k.py + oy;
				if (at >= c0 && at < c1) kps.add(k);
			}
			oct.releaseDog();
			if (next != null) {
				// the next base's pixel i is level steps' pixel 2i (a0 is even: halo and chunk are)
				final float[] src = oct.gauss[params.steps];
				for (int y = 0; y < nh; y++) {
					if (!alongX && (2 * y < c0 || 2 * y >= c1)) continue;
					final int row = (2 * y - oy) * cw;
					final int xa = alongX ? (c0 + 1) / 2 : 0, xb = alongX ? Math.min(nw, (c1 + 1) / 2) : nw;
					for (int x = xa; x < xb; x++)
						next[y * nw + x] = src[row + 2 * x - ox];
				}
			}
			describe(oct, kps, params, par, ex0, ey0, roi, features);
		}
		return next;
	}

	/**
	 * Mapped intensities are clamped to +-this (NaN reads as black): a 32-bit image or a display range from a
	 * project can map a pixel to an infinity, and one infinity makes every blur and DoG around it NaN.
	 */
	static final float INTENSITY_LIMIT = 1e6f;

	/** Reads the rectangle, mapped to [0,1] by the source's black and white (then clamped, see above). */
	static float[] read(final PixelSource source, final int x0, final int y0, final int w, final int h)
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
