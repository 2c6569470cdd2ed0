package org.overlaplens.fit;

import java.util.*;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.*;

public class Probe5 {
	public static void main(String[] a) {
		SyntheticMatches s = SyntheticMatches.grid(1024, 3, 3, 0.25);
		PolynomialModel truth = LensEstimatorTest.nonRadialTruth(1024);
		List<PointMatch> m = s.matches(truth, 800, 0.3, 0.02, 21);
		System.out.println("matches " + m.size());
		for (String fam : FitOptions.FAMILIES) {
		FitOptions o = new FitOptions(); o.model = fam; o.degree = 3; o.folds = 0;
		long t0 = System.nanoTime();
		LensFit f = LensEstimator.estimate(m, s.sizes, s.perturbedOffsets(3, 22), s.ids.get(0), o);
		System.out.println(fam + " " + (System.nanoTime()-t0)/1e9 + " evals " + LensEstimator.EVALS + " cond " + f.conditionNumber + " " + f.after);
		LensEstimator.EVALS = 0;
		}
	}
}
