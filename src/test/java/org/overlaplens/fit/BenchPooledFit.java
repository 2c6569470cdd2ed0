package org.overlaplens.fit;

import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import org.overlaplens.match.PointMatch;
import org.overlaplens.model.RadialDivisionModel;

/**
 * Benchmark (not a unit test) of issue 18: the driver's heap and time for one pooled fit (as estimate
 * --all-layers runs it) over L report-scale layers of synthetic matches - the report's Table 1 geometry at
 * 12288 px, about 2500 matches per Mpx^2 of overlap (~157k per layer, as the 16-bit report-scale estimate
 * finds), 0.3 px noise, 2% outliers, each layer its own montage with its own fixed tile. Prints the heap
 * held by the matches, the peak heap during the fit (the sum of the heap pools' peaks: an upper bound) and
 * the fit's wall time. Run each L in its own JVM (scripts/bench-fit.sh pooled L) so the peaks are its own.
 * Args: [layers=1] [matches per Mpx^2=2500] [threads=2] [folds=5].
 */
public final class BenchPooledFit {

	public static void main(final String[] args) {
		final int layers = args.length > 0 ? Integer.parseInt(args[0]) : 1;
		final double density = args.length > 1 ? Double.parseDouble(args[1]) : 2500;
		final int threads = args.length > 2 ? Integer.parseInt(args[2]) : 2;
		final int folds = args.length > 3 ? Integer.parseInt(args[3]) : 5;
		final int w = 12288;
		final RadialDivisionModel truth = RadialDivisionModel.division(w, w, 2e-11, 0.52 * w, 0.48 * w);
		final SyntheticMatches one = SyntheticMatches.report(w);
		final SyntheticMatches all = new SyntheticMatches(w, w);
		final List<PointMatch> matches = new ArrayList<>();
		final List<String> alsoFixed = new ArrayList<>();
		for (int z = 0; z < layers; z++) {
			final String prefix = "z" + z + "-";
			// one id string per tile, as a project's matches share them
			final java.util.Map<String, String> id = new java.util.HashMap<>();
			for (final String t : one.ids) id.put(t, prefix + t);
			for (final PointMatch m : one.matches(truth, density, 0.3, 0.02, 100 + z))
				matches.add(new PointMatch(id.get(m.tileA), m.xa, m.ya, id.get(m.tileB), m.xb, m.yb));
			for (final String t : one.ids) {
				final double[] o = one.offsets.get(t);
				all.tile(id.get(t), o[0], o[1]);
			}
			if (z > 0) alsoFixed.add(prefix + one.ids.get(0));
		}
		final FitOptions o = FitOptions.reportMethod();
		o.threads = threads;
		o.folds = folds;
		final double matchesMb = usedMb();
		for (final MemoryPoolMXBean p : ManagementFactory.getMemoryPoolMXBeans()) p.resetPeakUsage();
		final long t0 = System.nanoTime();
		final LensFit fit = LensEstimator.estimate(matches, all.sizes, all.perturbedOffsets(3, 7), all.ids.get(0),
			alsoFixed, o);
		final double secs = (System.nanoTime() - t0) / 1e9;
		long peak = 0;
		for (final MemoryPoolMXBean p : ManagementFactory.getMemoryPoolMXBeans())
			if (p.getType() == MemoryType.HEAP) peak += p.getPeakUsage().getUsed();
		System.out.printf(Locale.ROOT, "%d layers, %d matches (%d inliers), %d parameters, -Xmx%d MB, %d threads, " +
			"%d folds: heap after building the matches %.0f MB, peak heap during the fit %.0f MB, fit %.1f s; " +
			"K %.4g +- %.2g (truth %.4g)%n", layers, matches.size(), fit.inliers, fit.modelValues.length + 2 * 3 * layers,
			Runtime.getRuntime().maxMemory() >> 20, threads, folds, matchesMb, peak / 1048576.0, secs, fit.modelValues[0],
			fit.modelStandardErrors[0], truth.reportValues()[0]);
	}

	private static double usedMb() {
		System.gc();
		final Runtime r = Runtime.getRuntime();
		return (r.totalMemory() - r.freeMemory()) / 1048576.0;
	}
}
