package org.overlaplens.fit;

import java.util.ArrayList;
import java.util.List;
import org.overlaplens.OverlapLensException;
import org.overlaplens.util.Cancellation;
import org.overlaplens.util.Parallel;

/**
 * The report's offset sweep (section 4.1, Figures 2-5): the second tile's origin is shifted by (dx, dy)
 * over a grid; in each cell the offsets stay fixed and the report's mean-distance objective is minimised.
 * Each cell starts from the neighbouring cell's optimum and from the undistorted middle, the better end wins.
 */
public final class OffsetSweep {

	/** One cell; K in px^-2, centre in px. */
	public static final class Row {
		public final double dx, dy, k, xc, yc, d, objective;
		public final boolean converged;
		public final int evaluations;

		Row(final double dx, final double dy, final double k, final double xc, final double yc, final double d,
			final double objective, final boolean converged, final int evaluations)
		{
			this.dx = dx;
			this.dy = dy;
			this.k = k;
			this.xc = xc;
			this.yc = yc;
			this.d = d;
			this.objective = objective;
			this.converged = converged;
			this.evaluations = evaluations;
		}
	}

	private OffsetSweep() {}

	/** "-50:50:5" -> -50, -45, ..., 50. */
	public static double[] range(final String spec) {
		final String[] f = spec.split(":");
		try {
			if (f.length != 3) throw new NumberFormatException();
			final double a = Double.parseDouble(f[0]), b = Double.parseDouble(f[1]), s = Double.parseDouble(f[2]);
			if (!(s > 0) || b < a || (b - a) / s > 10000) throw new NumberFormatException();
			final int n = (int) Math.floor((b - a) / s + 1e-9) + 1;
			final double[] v = new double[n];
			for (int i = 0; i < n; i++) v[i] = a + i * s;
			return v;
		}
		catch (final NumberFormatException e) {
			throw new OverlapLensException("sweep range '" + spec + "' must be FROM:TO:STEP with STEP > 0, e.g. -50:50:5");
		}
	}

	/**
	 * Sweeps tile index moved of the objective over dxs x dys (rows in dy-major order: all dx for the first
	 * dy, then the next).
	 */
	public static List<Row> run(final MeanDistanceObjective base, final int moved, final double[] dxs,
		final double[] dys)
	{
		return run(base, moved, dxs, dys, 1);
	}

	/**
	 * As {@link #run(MeanDistanceObjective, int, double[], double[])}; with threads > 1 each cell's two starts
	 * are minimised side by side (the cells themselves form a chain of warm starts). Same rows for any threads.
	 */
	public static List<Row> run(final MeanDistanceObjective base, final int moved, final double[] dxs,
		final double[] dys, final int threads)
	{
		final List<Row> rows = new ArrayList<>();
		final double mx = base.mx, my = base.my;
		// two starts per cell: more threads than that would idle
		try (Parallel parallel = threads > 1 ? new Parallel(Math.min(threads, 2)) : null) {
			double[] warm = { 0, 0, 0 };
			for (final double dy : dys) for (final double dx : dxs) {
				Cancellation.check(); // a user's stop between cells (Fiji's cancel)
				final double[] ox = base.ox.clone(), oy = base.oy.clone();
				ox[moved] += dx;
				oy[moved] += dy;
				final MeanDistanceObjective f = base.withOffsets(ox, oy);
				final MeanDistanceMinimizer.Result r = MeanDistanceMinimizer.minimise(f, new double[][] { warm, { 0, 0,
					0 } }, parallel);
				warm = new double[] { r.k, r.cx, r.cy };
				rows.add(new Row(dx, dy, r.k / (mx * mx), mx + r.cx * mx, my + r.cy * my, r.meanD, r.objective,
					r.converged, r.evaluations));
			}
		}
		return rows;
	}

	/** The cell with the lowest objective. */
	public static Row best(final List<Row> rows) {
		Row b = null;
		for (final Row r : rows) if (b == null || r.objective < b.objective) b = r;
		return b;
	}
}
