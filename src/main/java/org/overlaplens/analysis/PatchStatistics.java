package org.overlaplens.analysis;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

import org.overlaplens.util.Bins;

/**
 * The report's Figure 1 (section 3.1): the 4-way region cut into divisions x divisions patches (4 x 4:
 * 300 x 300 px for the report's 1200 x 1200 region, proportionally smaller for smaller regions); per tile
 * pair and patch, the number of matches and the mean and sample standard deviation of dx and dy (see
 * {@link PairDifferences} for their definition). A match belongs to the patch of its fixed tile's point.
 */
public final class PatchStatistics {

	public static final int DEFAULT_DIVISIONS = 4;

	/** One patch of one pair; means are NaN without matches, standard deviations NaN below 2. */
	public static final class Patch {

		public final String pair;
		public final int row, col, n;
		public final double x0, y0, x1, y1;
		public final double meanDx, stdDx, meanDy, stdDy;

		Patch(final String pair, final int row, final int col, final double x0, final double y0, final double x1,
			final double y1, final Moments mx, final Moments my)
		{
			this.pair = pair;
			this.row = row;
			this.col = col;
			this.x0 = x0;
			this.y0 = y0;
			this.x1 = x1;
			this.y1 = y1;
			n = mx.n;
			meanDx = mx.mean();
			stdDx = mx.sd();
			meanDy = my.mean();
			stdDy = my.sd();
		}
	}

	private PatchStatistics() {}

	/** Patches of every pair, ordered by pair (as given), then row, then column. */
	public static List<Patch> compute(final List<PairDifferences> pairs, final double width, final double height,
		final int divisions)
	{
		if (divisions < 1) throw new IllegalArgumentException("divisions must be at least 1");
		final List<Patch> out = new ArrayList<>();
		for (final PairDifferences d : pairs) {
			final Moments[] mx = new Moments[divisions * divisions], my = new Moments[mx.length];
			for (int k = 0; k < mx.length; k++) {
				mx[k] = new Moments();
				my[k] = new Moments();
			}
			for (int i = 0; i < d.size(); i++) {
				// the bins of the patch bounds below and of BandRegression's bands, exactly (NaN: none)
				final int c = Bins.index(d.x[i], width, divisions), r = Bins.index(d.y[i], height, divisions);
				if (c < 0 || r < 0) continue;
				mx[r * divisions + c].add(d.dx[i]);
				my[r * divisions + c].add(d.dy[i]);
			}
			for (int r = 0; r < divisions; r++)
				for (int c = 0; c < divisions; c++)
					out.add(new Patch(d.pair, r, c, Bins.lower(c, width, divisions), Bins.lower(r, height, divisions), Bins
						.lower(c + 1, width, divisions), Bins.lower(r + 1, height, divisions), mx[r * divisions + c],
						my[r * divisions + c]));
		}
		return Collections.unmodifiableList(out);
	}

	/** Running mean and variance (Welford), stable for many samples near a large mean. */
	static final class Moments {

		int n;
		double mean, m2;

		void add(final double v) {
			n++;
			final double d = v - mean;
			mean += d / n;
			m2 += d * (v - mean);
		}

		double mean() {
			return n == 0 ? Double.NaN : mean;
		}

		double sd() {
			return n < 2 ? Double.NaN : Math.sqrt(m2 / (n - 1));
		}
	}
}
