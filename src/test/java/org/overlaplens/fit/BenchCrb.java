package org.overlaplens.fit;

import java.util.List;
import java.util.Locale;

import org.overlaplens.match.PointMatch;
import org.overlaplens.model.RadialDivisionModel;

/**
 * Benchmark (not a unit test): efficiency of the default estimator against the Cramer-Rao bound on
 * the report's geometry scaled to the given tile size: sd(K) and sd(centre) over noise seeds divided
 * by the bound computed from the Jacobian at the truth. Args: [tile width] [matches per Mpx^2] [seeds].
 */
public final class BenchCrb {

	public static void main(final String[] args) {
		final int w = args.length > 0 ? Integer.parseInt(args[0]) : 2048;
		final double density = args.length > 1 ? Double.parseDouble(args[1]) : 2000;
		final int seeds = args.length > 2 ? Integer.parseInt(args[2]) : 25;
		final double sigma = 0.3;
		final double s = w / 12288.0;
		// the report's K = 2e-11 at 12288 px, scaled so the corner shift is the same fraction of the tile
		final double k = 2e-11 / (s * s);
		final SyntheticMatches g = SyntheticMatches.report(w);
		final RadialDivisionModel truth = RadialDivisionModel.division(w, w, k, 0.5 * w, 0.5 * w);
		final List<PointMatch> exact = g.matches(truth, density, 0, 0, 1);
		final double[] bound = CramerRao.modelBound(exact, g.sizes, g.offsets, "T0", truth, sigma);
		final FitOptions o = FitOptions.reportMethod();
		o.folds = 0;
		final double[][] est = new double[seeds][];
		long t0 = System.nanoTime();
		for (int i = 0; i < seeds; i++) {
			final List<PointMatch> m = g.matches(truth, density, sigma, 0.02, 1000 + i);
			est[i] = LensEstimator.estimate(m, g.sizes, g.perturbedOffsets(3, 2000 + i), "T0", o).modelValues;
		}
		final double secs = (System.nanoTime() - t0) / 1e9;
		final String[] names = truth.reportNames();
		System.out.printf(Locale.ROOT, "tile %d px, %d matches, noise %.2f px, 2%% outliers, %d seeds, %.2f s per fit%n",
			w, exact.size(), sigma, seeds, secs / seeds);
		for (int j = 0; j < names.length; j++) {
			double sum = 0, sum2 = 0;
			for (final double[] e : est) sum += e[j];
			final double mean = sum / seeds;
			for (final double[] e : est) sum2 += (e[j] - mean) * (e[j] - mean);
			final double sd = Math.sqrt(sum2 / (seeds - 1));
			System.out.printf(Locale.ROOT, "%-3s truth %.6g mean %.6g sd %.4g bound %.4g efficiency sd/bound %.2f%n",
				names[j], truth.reportValues()[j], mean, sd, bound[j], sd / bound[j]);
		}
	}
}
