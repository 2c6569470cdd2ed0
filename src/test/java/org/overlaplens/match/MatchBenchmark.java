package org.overlaplens.match;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.SplittableRandom;

import org.overlaplens.sift.Feature;

/**
 * Benchmark (not a unit test; run by scripts/bench-match.sh): matching one 1200 x 12288 overlap strip
 * pair with about 100,000 features in each tile, with the known offsets, and the translation estimate
 * with an offset error of (37, -45) px. Prints the median of several timed runs after a warm-up.
 */
public final class MatchBenchmark {

	public static void main(final String[] args) {
		final int n = args.length > 0 ? Integer.parseInt(args[0]) : 100000;
		final int threads = args.length > 1 ? Integer.parseInt(args[1]) : 1;
		final SplittableRandom rnd = new SplittableRandom(42);
		final List<Feature> a = new ArrayList<>(n), b = new ArrayList<>(n);
		// the strip is T0's right edge and T1's left edge; B sees each point 11081.8 px further left
		final double ox = 11081.8, oy = -10.1;
		for (int i = 0; i < n; i++) {
			final double x = 11088 + rnd.nextDouble() * 1200, y = rnd.nextDouble() * 12288;
			final byte[] base = new byte[128];
			for (int k = 0; k < 128; k++) base[k] = (byte) rnd.nextInt(120);
			a.add(new Feature(x, y, 2, 0, noisy(base, rnd)));
			// 80% of A's points are seen by B (with 1 px noise), the rest of B are other points
			if (rnd.nextDouble() < 0.8) b.add(new Feature(x - ox + rnd.nextDouble() - 0.5, y - oy + rnd.nextDouble() - 0.5,
				2, 0, noisy(base, rnd)));
			else b.add(new Feature(rnd.nextDouble() * 1200, rnd.nextDouble() * 12288, 2, 0, noisy(base, rnd)));
		}
		final TileGeometry ta = TileGeometry.translated("0", 12288, 12288, 0, 0);
		final TileGeometry tb = TileGeometry.translated("1", 12288, 12288, ox, oy);
		final FeatureIndex ia = new FeatureIndex(a), ib = new FeatureIndex(b);
		final WindowMatcher matcher = new WindowMatcher().threads(threads);
		final double[] times = new double[9], cpu = new double[9];
		final java.lang.management.ThreadMXBean bean = java.lang.management.ManagementFactory.getThreadMXBean();
		int matches = 0;
		for (int rep = -3; rep < times.length; rep++) {
			// fresh indices each time, so the grid build is part of what is timed
			final FeatureIndex fa = new FeatureIndex(a), fb = new FeatureIndex(b);
			final long c0 = bean.getCurrentThreadCpuTime(), t0 = System.nanoTime();
			matches = matcher.match(fa, ta, fb, tb).size();
			final double s = (System.nanoTime() - t0) * 1e-9, c = (bean.getCurrentThreadCpuTime() - c0) * 1e-9;
			if (rep >= 0) {
				times[rep] = s;
				cpu[rep] = c;
			}
		}
		Arrays.sort(times);
		Arrays.sort(cpu);
		System.out.printf(Locale.ROOT, "window matching (w=10, t=200, mutual, %d thread(s)): %d x %d features, %d matches, " +
			"median %.3f s wall (min %.3f, max %.3f), %s; grid build included, feature copy not%n", threads, n, n,
			matches, times[times.length / 2], times[0], times[times.length - 1], threads == 1 ? String.format(Locale.ROOT,
				"median %.3f s CPU of this thread", cpu[cpu.length / 2]) : "CPU not summed over threads");
		final double[] reused = new double[7];
		for (int rep = -3; rep < reused.length; rep++) {
			final long t0 = System.nanoTime();
			matcher.match(ia, ta, ib, tb);
			if (rep >= 0) reused[rep] = (System.nanoTime() - t0) * 1e-9;
		}
		Arrays.sort(reused);
		System.out.printf(Locale.ROOT, "same, feature indices reused (grids cached, as for a tile's several pairs): " +
			"median %.3f s%n", reused[reused.length / 2]);
		final TileGeometry wrong = tb.shifted(37, -45);
		final double[] te = new double[5];
		TranslationEstimate e = null;
		for (int rep = -2; rep < te.length; rep++) {
			final long t0 = System.nanoTime();
			e = new TranslationEstimator().estimate(ia, ta, ib, wrong);
			if (rep >= 0) te[rep] = (System.nanoTime() - t0) * 1e-9;
		}
		Arrays.sort(te);
		System.out.printf(Locale.ROOT, "translation estimate (tolerance 64 px, 20000 samples): median %.3f s, %s%n",
			te[te.length / 2], e);
	}

	private static byte[] noisy(final byte[] base, final SplittableRandom rnd) {
		final byte[] d = new byte[128];
		for (int k = 0; k < 128; k++) d[k] = (byte) Math.max(0, Math.min(255, (base[k] & 0xff) + rnd.nextInt(7) - 3));
		return d;
	}
}
