package org.overlaplens.sift;

import java.util.List;

/**
 * scripts/bench-sift.sh: times our SIFT on a full-resolution EM-like 1200 x 12288 strip with 1 and 2
 * threads and BoofCV's SIFT on the same strip. A benchmark main, not a test.
 */
public final class SiftBenchmark {

	public static void main(final String[] args) {
		final int w = args.length > 0 ? Integer.parseInt(args[0]) : 1200;
		final int h = args.length > 1 ? Integer.parseInt(args[1]) : 12288;
		final String which = args.length > 2 ? args[2] : "both";
		final boolean ours = !which.equals("boof"), boof = !which.equals("ours");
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
