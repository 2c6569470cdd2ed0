package org.overlaplens.fit;

import java.util.*;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.RadialDivisionModel;

public class Probe3 {
	public static void main(String[] a) {
		SyntheticMatches s = new SyntheticMatches(2048, 2048).tile("T0", 0, 0).tile("T1", 11081.8/6, -10.1/6);
		RadialDivisionModel truth = RadialDivisionModel.division(2048, 2048, 3e-9, 1060, 990);
		List<PointMatch> m = s.matches(truth, 2000, 0.3, 0.0, 1);
		Map<String,double[]> off = new LinkedHashMap<>(s.offsets);
		double ex = Double.parseDouble(a[0]), ey = Double.parseDouble(a[1]);
		off.put("T1", new double[]{s.offsets.get("T1")[0] + ex, s.offsets.get("T1")[1] + ey});
		MatchData d = MatchData.of(m, s.sizes, off, "T0");
		System.out.println("matches " + m.size());
		for (String reg : new String[]{"none", "r1", "r2", "r4"}) {
		FitOptions o = new FitOptions(); o.regularizer = reg;
		PaperObjective f = PaperEstimate.objective(d, o, null);
		double[] tk = truth.parameters();
		System.out.println(reg + " truth D " + f.meanD(tk[0], tk[1], tk[2]) + " zero " + f.meanD(0,0,0));
			long t0 = System.nanoTime();
			PaperFit.Result r = PaperFit.minimise(f, PaperFit.defaultStarts());
			System.out.printf("  -> K %.4g xc %.1f yc %.1f D %.4f obj %.4f ev %d conv %b  %.3fs%n", r.k/1024/1024, 1024+1024*r.cx, 1024+1024*r.cy, r.meanD, r.objective, r.evaluations, r.converged, (System.nanoTime()-t0)/1e9);
		}
	}
}
