package org.overlaplens.fit;

import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.overlaplens.match.PointMatch;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.plot.Png;
import org.overlaplens.plot.SweepFigure;

/**
 * Benchmark (not a unit test): the report's offset sweep (dx -50:50:5, dy -10:10:5 = 105 cells) on
 * setting 1 (T0, T1) scaled to 2048 px tiles, T1's offset 5 px, -3 px off; for each regulariser the
 * time, the best cell, and sweep-REG.csv / sweep-REG.png in the output folder. Args: [out dir] [density].
 */
public final class BenchSweep {

	public static void main(final String[] args) {
		final Path out = Paths.get(args.length > 0 ? args[0] : "target/bench-sweep");
		final double density = args.length > 1 ? Double.parseDouble(args[1]) : 1000;
		final int w = 2048;
		final SyntheticMatches s = new SyntheticMatches(w, w).tile("T0", 0, 0).tile("T1", 11081.8 / 6, -10.1 / 6);
		final RadialDivisionModel truth = RadialDivisionModel.division(w, w, 3e-9, 1060, 990);
		final List<PointMatch> m = s.matches(truth, density, 0.3, 0, 1);
		final Map<String, double[]> off = new LinkedHashMap<>(s.offsets);
		off.put("T1", new double[] { s.offsets.get("T1")[0] + 5, s.offsets.get("T1")[1] - 3 });
		final double[] dxs = OffsetSweep.range("-50:50:5"), dys = OffsetSweep.range("-10:10:5");
		System.out.println(m.size() + " matches; truth K 3e-9, centre (1060, 990); T1 offset error (+5, -3)");
		for (final Regularizer reg : Regularizer.values()) {
			final FitOptions o = FitOptions.reportMethod();
			o.regularizer = reg;
			final MeanDistanceObjective f = SweepObjective.of(m, s.sizes, off, "T0", o);
			OffsetSweep.run(f, 1, dxs, dys); // warm-up (JIT)
			final long t0 = System.nanoTime();
			final List<OffsetSweep.Row> rows = OffsetSweep.run(f, 1, dxs, dys);
			final double secs = (System.nanoTime() - t0) / 1e9;
			final OffsetSweep.Row b = OffsetSweep.best(rows);
			System.out.printf(java.util.Locale.ROOT,
				"%-4s %d cells %.3f s; best cell dx %.0f dy %.0f: K %.3g xc %.0f yc %.0f D %.3f%n", reg, rows.size(), secs,
				b.dx, b.dy, b.k, b.xc, b.yc, b.d);
			org.overlaplens.util.AtomicFiles.write(out.resolve("sweep-" + reg + ".csv"), org.overlaplens.io.AnalysisCsv
				.sweep(rows));
			org.overlaplens.util.AtomicFiles.writeBytes(out.resolve("sweep-" + reg + ".png"), Png.encode(SweepFigure.draw(
				"Setting 1 (T0, T1), regularizer " + reg, rows, dxs, dys)));
		}
	}
}
