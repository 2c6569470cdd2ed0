package org.overlaplens.fit;

import java.util.List;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.RadialDivisionModel;

public class Probe {
	public static void main(String[] a) {
		SyntheticMatches s = SyntheticMatches.report(2048);
		RadialDivisionModel truth = RadialDivisionModel.division(2048, 2048, 3e-9, 1060, 990);
		List<PointMatch> m = s.matches(truth, 2000, 0.3, 0.03, 1);
		System.out.println("matches " + m.size());
		FitOptions o = new FitOptions();
		long t0 = System.nanoTime();
		LensFit f = LensEstimator.estimate(m, s.sizes, s.perturbedOffsets(3, 2), "T0", o);
		System.out.println("time " + (System.nanoTime() - t0) / 1e9);
		System.out.println(java.util.Arrays.toString(f.modelValues) + " se " + java.util.Arrays.toString(f.modelStandardErrors));
		for (String id : s.ids) System.out.println(id + " " + java.util.Arrays.toString(f.offsets.get(id)) + " true " + java.util.Arrays.toString(s.offsets.get(id)));
		System.out.println("before " + f.before + "\nafter " + f.after + "\nheld " + f.heldout + " inl " + f.inliers + "/" + f.total + " cond " + f.conditionNumber + " " + f.warnings);
		o.objective = "paper"; o.folds = 0;
		for (String reg : new String[]{"none","r2"}) {
			o.regularizer = reg;
			t0 = System.nanoTime();
			try {
			f = LensEstimator.estimate(m, s.sizes, s.perturbedOffsets(3, 2), "T0", o);
			System.out.println(reg + " time " + (System.nanoTime() - t0) / 1e9 + " " + java.util.Arrays.toString(f.modelValues) + " D " + f.paperD + " after " + f.after);
			} catch (Exception e) { System.out.println(e); }
		}
	}
}
