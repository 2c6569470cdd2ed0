package org.overlaplens.fit;

import java.util.List;
import java.util.Locale;

import org.overlaplens.match.PointMatch;
import org.overlaplens.model.RadialDivisionModel;

/**
 * Benchmark (not a unit test) of issue 25 item 2: the fit stage at the report's scale (Table 1's 2x2 at 12288 px,
 * about 2500 matches per Mpx^2 of overlap, ~157k matches, 0.3 px noise, 2% outliers) with the method's path
 * (--model division --tile-model translation), with the defaults (--model auto --tile-model auto, choosing on
 * {@link MatchSubsample}'s subsample), and, unless the first argument is "fast", the defaults choosing on all
 * matches (the cost before the subsample). Prints each one's time and chosen model.
 * Args: [all|fast] [threads=2] [matches per Mpx^2=2500].
 */
public final class BenchChoice {

	public static void main(final String[] args) {
		final boolean full = !(args.length > 0 && args[0].equals("fast"));
		final int threads = args.length > 1 ? Integer.parseInt(args[1]) : 2;
		final double density = args.length > 2 ? Double.parseDouble(args[2]) : 2500;
		final int w = 12288;
		final RadialDivisionModel truth = RadialDivisionModel.division(w, w, 2e-11, 0.52 * w, 0.48 * w);
		final SyntheticMatches s = SyntheticMatches.report(w);
		final List<PointMatch> matches = s.matches(truth, density, 0.3, 0.02, 100);
		System.out.printf(Locale.ROOT, "%d matches, %d threads, -Xmx%d MB%n", matches.size(), threads, Runtime
			.getRuntime().maxMemory() >> 20);
		run("method (division, translation)", FitOptions.reportMethod(), s, matches, threads);
		run("defaults (auto, auto; subsample of " + MatchSubsample.LIMIT + ")", new FitOptions(), s, matches, threads);
		if (full) {
			MatchSubsample.LIMIT = Integer.MAX_VALUE;
			run("defaults (auto, auto; all matches)", new FitOptions(), s, matches, threads);
		}
	}

	private static void run(final String what, final FitOptions o, final SyntheticMatches s,
		final List<PointMatch> matches, final int threads)
	{
		o.threads = threads;
		for (final java.lang.management.MemoryPoolMXBean b : java.lang.management.ManagementFactory
			.getMemoryPoolMXBeans())
			b.resetPeakUsage();
		final long t0 = System.nanoTime(), c0 = cpuNanos();
		final LensFit fit = LensEstimator.estimate(matches, s.sizes, s.perturbedOffsets(3, 7), s.ids.get(0), o);
		final double secs = (System.nanoTime() - t0) / 1e9, cpu = (cpuNanos() - c0) / 1e9;
		long peak = 0;
		for (final java.lang.management.MemoryPoolMXBean b : java.lang.management.ManagementFactory
			.getMemoryPoolMXBeans())
			if (b.getType() == java.lang.management.MemoryType.HEAP) peak += b.getPeakUsage().getUsed();
		final ModelChoiceRecord r = fit.modelChoice;
		System.out.printf(Locale.ROOT, "%s: %.1f s wall, %.1f s cpu, peak heap %d MB (pools' sum), %s%s with %s tiles, after rms %.4f px, verdict %s%s%n", what, secs,
			cpu, peak >> 20, fit.model.type(), fit.model.type().equals("polynomial") ? " d=" + o.degree : "", fit.tileModel.label(),
			fit.after.rms, Verdict.of(fit).decision.label, r == null ? "" : String.format(Locale.ROOT,
				" (chosen: %s; choice on %d of %d matches)", r.last().chosen().label(), r.matchesUsed, r.matchesTotal));
	}

	/** CPU time of the whole process (all threads): comparable across runs on a shared machine, unlike wall time. */
	static long cpuNanos() {
		return ((com.sun.management.OperatingSystemMXBean) java.lang.management.ManagementFactory
			.getOperatingSystemMXBean()).getProcessCpuTime();
	}
}
