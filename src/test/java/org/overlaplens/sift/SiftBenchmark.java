package org.overlaplens.sift;

import java.util.List;

/**
 * scripts/bench-sift.sh: times our SIFT on a full-resolution EM-like 1200 x 12288 strip with 1 and 2
 * threads, BoofCV's and mpicbg's SIFT on the same strip; and ({@code quality}) features, correct matches and
 * localisation of ours and mpicbg's on a pair of strips with a known shift. A benchmark main, not a test.
 */
public final class SiftBenchmark {

	public static void main(final String[] args) {
		final int w = args.length > 0 ? Integer.parseInt(args[0]) : 1200;
		final int h = args.length > 1 ? Integer.parseInt(args[1]) : 12288;
		final String which = args.length > 2 ? args[2] : "both";
		if (which.equals("quality")) {
			quality(w, h, args.length > 3 ? Double.parseDouble(args[3]) : 5);
			return;
		}
		final boolean mpicbg = which.equals("mpicbg");
		final boolean ours = !which.equals("boof") && !mpicbg, boof = !which.equals("ours") && !mpicbg;
		long t = System.nanoTime();
		// Density 5: about as many features per strip as mpicbg found on real EM strips (~100k).
		final double density = args.length > 3 ? Double.parseDouble(args[3]) : 5;
		final String em = System.getProperty("overlaplens.bench.em");
		final float[] img = em != null ? mirrorTiled(em, w, h) : SyntheticTexture.random(7, w, h, density).render(w, h,
			0, 0, 1, 0.03, 11);
		if (em != null) System.out.println("strip: " + em + " mirror-tiled");
		System.out.printf("strip %d x %d rendered in %.1f s%n", w, h, (System.nanoTime() - t) * 1e-9);
		final SiftParameters p = new SiftParameters();
		System.out.printf("max heap %.0f MB; runs 1 and 3 warm the JIT%n", Runtime.getRuntime().maxMemory() / 1e6);
		for (final int threads : ours ? new int[] { 1, 1, 2, 2 } : new int[0]) {
			final Runtime rt = Runtime.getRuntime();
			System.gc();
			final long before = rt.totalMemory() - rt.freeMemory();
			final HeapWatch watch = new HeapWatch();
			final long cpu0 = processCpuNanos();
			t = System.nanoTime();
			final List<Feature> f = Sift.extract(img, w, h, null, p, threads);
			final double sec = (System.nanoTime() - t) * 1e-9;
			final double cpu = (processCpuNanos() - cpu0) * 1e-9;
			watch.stop();
			System.out.printf("overlaplens SIFT threads=%d: %.2f s wall, %.2f s process CPU, %d features, peak heap " +
				"%.0f MB (image %.0f MB)%n", threads, sec, cpu, f.size(), watch.peakMb(), before / 1e6);
		}
		if (boof) BoofSift.benchmark(img, w, h);
		if (mpicbg) timeMpicbg(img, w, h);
	}

	/** mpicbg's FloatArray2DSIFT through --features mpicbg's adapter (one thread: it has no others), twice. */
	static void timeMpicbg(final float[] img, final int w, final int h) {
		if (!MpicbgSift.available()) {
			System.out.println("mpicbg SIFT: skipped, " + MpicbgSift.ABSENT);
			return;
		}
		final SiftParameters p = new SiftParameters();
		p.features = FeatureSource.MPICBG;
		for (int run = 0; run < 2; run++) {
			System.gc();
			final HeapWatch watch = new HeapWatch();
			final long cpu0 = processCpuNanos(), t = System.nanoTime();
			final List<Feature> f = Sift.extract(img, w, h, null, p, 1);
			final double sec = (System.nanoTime() - t) * 1e-9, cpu = (processCpuNanos() - cpu0) * 1e-9;
			watch.stop();
			System.out.printf("mpicbg SIFT (FloatArray2DSIFT, full resolution, 1 thread)%s: %.2f s wall, %.2f s process " +
				"CPU, %d features, peak heap %.0f MB%n", run == 0 ? " [JIT warm-up]" : "", sec, cpu, f.size(), watch.peakMb());
		}
	}

	/** The sub-pixel shift of the second strip of {@link #quality}. */
	static final double SHIFT_X = 2.37, SHIFT_Y = -1.62;

	/**
	 * Features, correct matches and localisation on the same pair of strips for ours and mpicbg's (where it is on
	 * the classpath): strip B is strip A's texture shifted by (2.37, -1.62) px, each with its own noise (sd 0.03);
	 * a feature of A matches the nearest descriptor of B within w = 10 px of its shifted position if closer than
	 * t = 200 (the report's rule); a match is correct within 1 px of the true shift, and localisation is the rms
	 * (and mean) of the correct matches' position errors. Times are of strip A, one thread, after a warm-up run.
	 */
	static void quality(final int w, final int h, final double density) {
		final SyntheticTexture tex = SyntheticTexture.random(7, w, h, density);
		final float[] a = tex.render(w, h, 0, 0, 1, 0.03, 11), b = tex.render(w, h, SHIFT_X, SHIFT_Y, 1, 0.03, 12);
		System.out.printf("strips %d x %d, B = A shifted by (%.2f, %.2f) px, noise sd 0.03 each; window 10 px, t = 200%n", w,
			h, SHIFT_X, SHIFT_Y);
		System.out.println("| SIFT | features A / B | matches | correct (< 1 px) | rms error of correct, px | mean error " +
			"x / y, px | wall / CPU s (strip A, 1 thread) |");
		System.out.println("|---|---|---|---|---|---|---|");
		// ours as estimate runs it (upright), ours rotation-invariant (as mpicbg's always is), mpicbg's
		for (final String label : new String[] { "overlaplens", "overlaplens --no-upright", "mpicbg" }) {
			final FeatureSource source = label.equals("mpicbg") ? FeatureSource.MPICBG : FeatureSource.OVERLAPLENS;
			if (source == FeatureSource.MPICBG && !MpicbgSift.available()) {
				System.out.println("| mpicbg | skipped: " + MpicbgSift.ABSENT + " |");
				continue;
			}
			final SiftParameters p = new SiftParameters();
			p.features = source;
			if (label.endsWith("--no-upright")) p.upright = false;
			Sift.extract(a, w, h, null, p, 1); // JIT warm-up
			final long t = System.nanoTime(), cpu0 = processCpuNanos();
			final List<Feature> fa = Sift.extract(a, w, h, null, p, 1);
			final double sec = (System.nanoTime() - t) * 1e-9, cpu = (processCpuNanos() - cpu0) * 1e-9;
			final List<Feature> fb = Sift.extract(b, w, h, null, p, 1);
			final WindowMatcher.Map shift = (x, y) -> new double[] { x + SHIFT_X, y + SHIFT_Y };
			final List<int[]> pairs = WindowMatcher.match(fa, fb, shift, 10, 200);
			int correct = 0;
			double s2 = 0, sx = 0, sy = 0;
			for (final double[] e : WindowMatcher.errors(fa, fb, pairs, shift)) {
				final double d = Math.hypot(e[0], e[1]);
				if (d >= 1) continue;
				correct++;
				s2 += d * d;
				sx += e[0];
				sy += e[1];
			}
			System.out.printf(java.util.Locale.ROOT, "| %s | %d / %d | %d | %d (%.1f%%) | %.3f | %+.3f / %+.3f | %.2f / %.2f |%n",
				label, fa.size(), fb.size(), pairs.size(), correct, 100.0 * correct / Math.max(1, pairs.size()), Math.sqrt(
					s2 / Math.max(1, correct)), sx / Math.max(1, correct), sy / Math.max(1, correct), sec, cpu);
		}
	}

	/** A real EM image (e.g. ../shared/data/isbi2012-sstem/0.png) tiled with mirroring (no seams), 0..1. */
	static float[] mirrorTiled(final String file, final int w, final int h) {
		final ij.ImagePlus imp = ij.IJ.openImage(file);
		if (imp == null) throw new IllegalArgumentException("cannot open " + file);
		final ij.process.ImageProcessor ip = imp.getProcessor().convertToFloat();
		final float[] src = (float[]) ip.getPixels();
		final int sw = ip.getWidth(), sh = ip.getHeight();
		final float[] out = new float[w * h];
		for (int y = 0; y < h; y++) {
			final int sy = GaussianBlur.mirror(y, sh);
			for (int x = 0; x < w; x++)
				out[y * w + x] = src[sy * sw + GaussianBlur.mirror(x, sw)] / 255f;
		}
		return out;
	}

	/** CPU time of the whole JVM (all threads, GC included): a fairer figure than wall time on a busy machine. */
	static long processCpuNanos() {
		final java.lang.management.OperatingSystemMXBean os = java.lang.management.ManagementFactory
			.getOperatingSystemMXBean();
		if (os instanceof com.sun.management.OperatingSystemMXBean)
			return ((com.sun.management.OperatingSystemMXBean) os).getProcessCpuTime();
		return 0;
	}

	/** Samples used heap every 5 ms on a daemon thread. */
	static final class HeapWatch {

		private volatile boolean running = true;
		private volatile long peak;
		private final Thread thread;

		HeapWatch() {
			thread = new Thread(() -> {
				final Runtime rt = Runtime.getRuntime();
				while (running) {
					peak = Math.max(peak, rt.totalMemory() - rt.freeMemory());
					try {
						Thread.sleep(5);
					}
					catch (final InterruptedException e) {
						return;
					}
				}
			});
			thread.setDaemon(true);
			thread.start();
		}

		void stop() {
			running = false;
		}

		double peakMb() {
			return peak / 1e6;
		}
	}
}
