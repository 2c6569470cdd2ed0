package org.overlaplens.analysis;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

import org.overlaplens.util.Bins;

/**
 * The report's Table 2 (section 3.2). Horizontal comparison: the 4-way region cut into bands of rows
 * (4 by default: [0,300), [300,600), ... for the report's 1200 px, proportionally narrower for smaller
 * regions); per pair and band, the least-squares line dx = slope * x + intercept. Vertical comparison:
 * bands of columns, dy = slope * y + intercept. x, y, dx, dy as in {@link PairDifferences} (region frame,
 * so the intercept is the difference at the region's left or top edge).
 */
public final class BandRegression {

	public static final int DEFAULT_BANDS = 4;
	public static final String HORIZONTAL = "horizontal", VERTICAL = "vertical";

	/** One row of Table 2; slope and intercept NaN below 2 distinct positions, r2 NaN when undefined. */
	public static final class Band {

		public final String pair, direction;
		public final double start, end;
		public final int n;
		public final double slope, intercept, r2;
		/** Standard error of the slope (residual sd / sqrt(Sxx)); NaN below 3 samples. Not in the CSV. */
		public final double slopeStdError;

		Band(final String pair, final String direction, final double start, final double end, final int n,
			final double slope, final double intercept, final double r2, final double slopeStdError)
		{
			this.slopeStdError = slopeStdError;
			this.pair = pair;
			this.direction = direction;
			this.start = start;
			this.end = end;
			this.n = n;
			this.slope = slope;
			this.intercept = intercept;
			this.r2 = r2;
		}
	}

	private BandRegression() {}

	/** All horizontal bands of every pair (pairs in the given order), then all vertical ones. */
	public static List<Band> compute(final List<PairDifferences> pairs, final double width, final double height,
		final int bands)
	{
		if (bands < 1) throw new IllegalArgumentException("bands must be at least 1");
		final List<Band> out = new ArrayList<>();
		for (final PairDifferences d : pairs)
			for (int k = 0; k < bands; k++) {
				out.add(fit(d.pair, HORIZONTAL, Bins.lower(k, height, bands), Bins.lower(k + 1, height, bands), d.y, d.x,
					d.dx));
			}
		for (final PairDifferences d : pairs)
			for (int k = 0; k < bands; k++) {
				out.add(fit(d.pair, VERTICAL, Bins.lower(k, width, bands), Bins.lower(k + 1, width, bands), d.x, d.y,
					d.dy));
			}
		return Collections.unmodifiableList(out);
	}

	/**
	 * Least squares of value on position over the samples whose band coordinate lies in [start, end) (the
	 * bounds of {@link Bins}, so a sample is in the band whose PatchStatistics patch row or column it is in;
	 * NaN in none).
	 */
	private static Band fit(final String pair, final String direction, final double start, final double end,
		final double[] band, final double[] position, final double[] value)
	{
		int n = 0;
		double sx = 0, sy = 0;
		for (int i = 0; i < band.length; i++)
			if (band[i] >= start && band[i] < end) {
				n++;
				sx += position[i];
				sy += value[i];
			}
		if (n == 0) return new Band(pair, direction, start, end, 0, Double.NaN, Double.NaN, Double.NaN, Double.NaN);
		final double mx = sx / n, my = sy / n;
		double sxx = 0, sxy = 0, syy = 0;
		for (int i = 0; i < band.length; i++)
			if (band[i] >= start && band[i] < end) {
				final double u = position[i] - mx, v = value[i] - my;
				sxx += u * u;
				sxy += u * v;
				syy += v * v;
			}
		if (!(sxx > 0)) return new Band(pair, direction, start, end, n, Double.NaN, Double.NaN, Double.NaN, Double.NaN);
		final double slope = sxy / sxx, intercept = my - slope * mx;
		final double r2 = syy > 0 ? sxy * sxy / (sxx * syy) : Double.NaN;
		final double se = n > 2 ? Math.sqrt(Math.max(0, syy - slope * sxy) / (n - 2) / sxx) : Double.NaN;
		return new Band(pair, direction, start, end, n, slope, intercept, r2, se);
	}
}
