package org.overlaplens.io;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.analysis.BandRegression;
import org.overlaplens.analysis.PairDifferences;
import org.overlaplens.analysis.PatchStatistics;
import org.overlaplens.fit.FitOptions;
import org.overlaplens.fit.OffsetSweep;
import org.overlaplens.fit.SweepObjective;
import org.overlaplens.fit.SyntheticMatches;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.util.AtomicFiles;

class AnalysisCsvTest {

	/** Means and spreads to 6 digits, whole numbers plain, empty patches NaN, small values in exponent form. */
	@Test
	void patchStatisticsAreWrittenRowByRow(@TempDir final Path dir) throws Exception {
		final PairDifferences d = new PairDifferences("T0T1", new double[] { 10, 20, 30, 60 }, new double[] { 10, 20,
			30, 10 }, new double[] { 1, 2, 4, 0.5 }, new double[] { 0, 0, 0, -1e-7 });
		final Path csv = dir.resolve("patch_stats.csv");
		AtomicFiles.write(csv, AnalysisCsv.patchStatistics(PatchStatistics.compute(Arrays.asList(d), 100, 100, 2)));
		assertEquals("pair,patch_row,patch_col,n,mean_dx,std_dx,mean_dy,std_dy\n" +
			"T0T1,0,0,3,2.33333,1.52753,0,0\n" +
			"T0T1,0,1,1,0.5,NaN,-1.00000e-07,NaN\n" +
			"T0T1,1,0,0,NaN,NaN,NaN,NaN\n" +
			"T0T1,1,1,0,NaN,NaN,NaN,NaN\n", new String(Files.readAllBytes(csv), StandardCharsets.UTF_8));
	}

	@Test
	void bandRegressionIsWrittenRowByRow(@TempDir final Path dir) throws Exception {
		final PairDifferences d = new PairDifferences("T0T1", new double[] { 10, 30, 50 }, new double[] { 10, 20, 30 },
			new double[] { 1, 2, 3 }, new double[] { 0, 0, 0 });
		final Path csv = dir.resolve("band_regression.csv");
		AtomicFiles.write(csv, AnalysisCsv.bandRegression(BandRegression.compute(Arrays.asList(d), 100, 100, 2)));
		assertEquals("pair,direction,band_start,band_end,n,slope,intercept,r2\n" +
			"T0T1,horizontal,0,50,3,0.05,0.5,1\n" +
			"T0T1,horizontal,50,100,0,NaN,NaN,NaN\n" +
			"T0T1,vertical,0,50,2,0,0,NaN\n" +
			"T0T1,vertical,50,100,1,NaN,NaN,NaN\n", new String(Files.readAllBytes(csv), StandardCharsets.UTF_8));
	}

	/** sweep.csv keeps every digit of a double and writes booleans and counts plainly (the old printf form). */
	@Test
	void sweepRowsKeepEveryDigit(@TempDir final Path dir) throws Exception {
		final SyntheticMatches s = new SyntheticMatches(1024, 1024).tile("T0", 0, 0).tile("T1", 920, -2);
		final List<PointMatch> m = s.matches(RadialDivisionModel.division(1024, 1024, 1e-8, 530, 500), 2000, 0.2, 0, 3);
		final FitOptions o = FitOptions.reportMethod();
		o.regularizer = org.overlaplens.fit.Regularizer.R2;
		final List<OffsetSweep.Row> rows = OffsetSweep.run(SweepObjective.of(m, s.sizes, s.offsets, "T0", o), 1,
			new double[] { -2, 0, 2.5 }, new double[] { 0 });
		final Path csv = dir.resolve("sweep.csv");
		AtomicFiles.write(csv, AnalysisCsv.sweep(rows));
		final StringBuilder want = new StringBuilder("dx,dy,K,xc,yc,D,converged,evaluations,objective\n");
		for (final OffsetSweep.Row r : rows)
			want.append(String.format(Locale.ROOT, "%s,%s,%s,%s,%s,%s,%b,%d,%s", r.dx, r.dy, r.k, r.xc, r.yc, r.d,
				r.converged, r.evaluations, r.objective)).append('\n');
		assertEquals(want.toString(), new String(Files.readAllBytes(csv), StandardCharsets.UTF_8));
		assertEquals("2.5,0.0,", Files.readAllLines(csv).get(3).substring(0, 8));
	}
}
