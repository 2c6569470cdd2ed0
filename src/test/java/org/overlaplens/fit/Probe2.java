package org.overlaplens.fit;

import java.util.*;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.RadialDivisionModel;

public class Probe2 {
	public static void main(String[] a) {
		SyntheticMatches s = SyntheticMatches.report(2048);
		RadialDivisionModel truth = RadialDivisionModel.division(2048, 2048, 3e-9, 1060, 990);
		List<PointMatch> m = s.matches(truth, 2000, 0.3, 0.0, 1);
		double err = Double.parseDouble(a[0]);
		Map<String,double[]> off = s.perturbedOffsets(err, 2);
		MatchData d = MatchData.of(m, s.sizes, off, "T0");
		FitOptions o = new FitOptions();
		PaperObjective f = PaperEstimate.objective(d, o, null);
		double[] tk = truth.parameters();
		System.out.println("truth D " + f.meanD(tk[0], tk[1], tk[2]) + " zero " + f.meanD(0,0,0));
		for (double cx : new double[]{0, 2, 5, 20, 100, -20, -100}) for (double cy : new double[]{0, 20, -20, 100}) {
			double[] st = {0, cx, cy};
			PaperFit.Result r = PaperFit.minimise(f, new double[][]{{0,cx,cy},{1e-3,cx,cy}, {-1e-3, cx, cy}});
			System.out.printf("start %6.1f %6.1f -> k %.4g cx %.3f cy %.3f D %.4f ev %d%n", cx, cy, r.k, r.cx, r.cy, r.meanD, r.evaluations);
		}
	}
}
