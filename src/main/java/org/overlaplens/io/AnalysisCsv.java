package org.overlaplens.io;

import java.util.List;

import org.overlaplens.analysis.BandRegression;
import org.overlaplens.analysis.PatchStatistics;
import org.overlaplens.fit.OffsetSweep;
import org.overlaplens.util.CsvWriter;
import org.overlaplens.util.Encoder;
import org.overlaplens.util.NumberText;

/**
 * The tables of the report's experiments as CSV: patch_stats.csv (Figure 1), band_regression.csv
 * (Table 2) and sweep.csv (the offset sweep, Figures 2-5). Undefined values are written as NaN; the
 * analysis tables shorten numbers to 6 significant digits, the sweep keeps every digit.
 */
public final class AnalysisCsv {

	public static final String PATCH_STATS_HEADER = "pair,patch_row,patch_col,n,mean_dx,std_dx,mean_dy,std_dy";
	public static final String BAND_REGRESSION_HEADER = "pair,direction,band_start,band_end,n,slope,intercept,r2";
	public static final String SWEEP_HEADER = "dx,dy,K,xc,yc,D,converged,evaluations,objective";

	private AnalysisCsv() {}

	public static Encoder patchStatistics(final List<PatchStatistics.Patch> patches) {
		return CsvWriter.encode(PATCH_STATS_HEADER, csv -> {
			for (final PatchStatistics.Patch p : patches)
				csv.add(p.pair).add(p.row).add(p.col).add(p.n).add(num(p.meanDx)).add(num(p.stdDx)).add(num(p.meanDy))
					.add(num(p.stdDy)).endRow();
		});
	}

	public static Encoder bandRegression(final List<BandRegression.Band> bands) {
		return CsvWriter.encode(BAND_REGRESSION_HEADER, csv -> {
			for (final BandRegression.Band b : bands)
				csv.add(b.pair).add(b.direction).add(num(b.start)).add(num(b.end)).add(b.n).add(num(b.slope)).add(num(
					b.intercept)).add(num(b.r2)).endRow();
		});
	}

	public static Encoder sweep(final List<OffsetSweep.Row> rows) {
		return CsvWriter.encode(SWEEP_HEADER, csv -> {
			for (final OffsetSweep.Row r : rows)
				csv.add(r.dx).add(r.dy).add(r.k).add(r.xc).add(r.yc).add(r.d).add(r.converged).add(r.evaluations).add(
					r.objective).endRow();
		});
	}

	private static String num(final double v) {
		return NumberText.integerOrTrimmed(v, 6);
	}
}
