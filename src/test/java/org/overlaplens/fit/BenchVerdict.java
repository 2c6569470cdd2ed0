package org.overlaplens.fit;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.overlaplens.OverlapLensException;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.RadialDivisionModel;

/**
 * Benchmark (not a unit test) of {@link Verdict}'s rules on synthetic matches: per geometry, family and true
 * field (none, or a 2.7 px division field), the decisions over seeds, and for "apply" the worst ratio of the
 * field error over the tile (modulo affine, against the truth) to the uncorrected error: above 1 the
 * correction the verdict let through made things worse. Args: [seeds] [matches per Mpx^2].
 */
public final class BenchVerdict {

	static final int W = 1024;

	public static void main(final String[] args) {
		final int seeds = args.length > 0 ? Integer.parseInt(args[0]) : 5;
		final double density = args.length > 1 ? Double.parseDouble(args[1]) : 3000;
		final Map<String, SyntheticMatches> geometries = new LinkedHashMap<>();
		geometries.put("2x1 @ 20%", new SyntheticMatches(W, W).tile("A", 0, 0).tile("B", 0.8 * W, 2.5));
		geometries.put("2x2 report", SyntheticMatches.report(W));
		geometries.put("3x3 @ 20%", SyntheticMatches.grid(W, 3, 3, 0.2));
		geometries.put("3x3 @ 50%", SyntheticMatches.grid(W, 3, 3, 0.5));
		final Object[][] families = { { ModelChoice.DIVISION, 5 }, { ModelChoice.BROWN, 5 },
			{ ModelChoice.POLYNOMIAL, 3 }, { ModelChoice.POLYNOMIAL, 5 } };
		for (final double k : new double[] { 0, 1.2e-8 }) {
			final RadialDivisionModel truth = RadialDivisionModel.division(W, W, k, 530, 495);
			final double none = CorrectionUncertainty.affineFreeSize(truth)[0];
			for (final Map.Entry<String, SyntheticMatches> g : geometries.entrySet()) for (final Object[] fam : families) {
				int apply = 0, nodist = 0, insufficient = 0, refused = 0;
				double worst = 0, worstError = 0;
				for (int i = 0; i < seeds; i++) {
					final SyntheticMatches s = g.getValue();
					final List<PointMatch> m = s.matches(truth, density, 0.3, 0.03, 100 + 7 * i);
					final FitOptions o = FitOptions.reportMethod();
					o.model = (ModelChoice) fam[0];
					o.degree = (Integer) fam[1];
					o.folds = 0;
					final LensFit f;
					try {
						f = LensEstimator.estimate(m, s.sizes, s.perturbedOffsets(3, 1100 + 7 * i), s.ids.get(0), o);
					}
					catch (final OverlapLensException e) {
						refused++;
						continue;
					}
					final Verdict v = Verdict.of(f);
					final double error = CorrectionUncertainty.affineFreeRms(f.model, truth);
					if (v.decision == Verdict.Decision.APPLY) {
						apply++;
						worstError = Math.max(worstError, error);
						if (none > 0) worst = Math.max(worst, error / none);
					}
					else if (v.decision == Verdict.Decision.NO_DISTORTION) nodist++;
					else insufficient++;
				}
				System.out.println(String.format(Locale.ROOT, "K=%-7s %-10s %-12s apply %d  no_distortion %d  " +
					"insufficient %d  refused %d  | apply: worst field error %.3f px (uncorrected %.3f px)", k == 0 ? "0" :
						"1.2e-8", g.getKey(), fam[0] + (fam[0] == ModelChoice.POLYNOMIAL ? " d=" + fam[1] : ""), apply,
					nodist, insufficient, refused, worstError, none));
			}
		}
	}
}
