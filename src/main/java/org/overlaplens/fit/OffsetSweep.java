package org.overlaplens.fit;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import org.overlaplens.OverlapLensException;
import org.overlaplens.util.Cancellation;
import org.overlaplens.util.NumberText;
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

		public Row(final double dx, final double dy, final double k, final double xc, final double yc, final double d,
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

	/** Below this displacement at the tile's half diagonal (px) a cell's K is taken as 0. */
	static final double FLAT_PX = 0.01;

	/**
	 * Whether a cell's minimum ran off instead of finding a lens: its centre more than a tile outside the
	 * tile (then the division model is a shift plus a linear field that can absorb the moved tile's offset and
	 * lower D below what the true lens gives), or K so small that it displaces no pixel of the tile by
	 * {@link #FLAT_PX} (|K| R^3 at the half diagonal R).
	 */
	public static boolean ranOff(final Row r, final double width, final double height) {
		return outside(r, width, height) || flat(r, width, height);
	}

	private static boolean outside(final Row r, final double width, final double height) {
		return !(r.xc >= -width && r.xc <= 2 * width && r.yc >= -height && r.yc <= 2 * height);
	}

	private static boolean flat(final Row r, final double width, final double height) {
		final double half = 0.5 * Math.hypot(width, height);
		return !(Math.abs(r.k) * half * half * half >= FLAT_PX);
	}

	/** The lowest objective among the cells that did not {@link #ranOff}; null when every cell did. */
	public static Row bestSettled(final List<Row> rows, final double width, final double height) {
		Row b = null;
		for (final Row r : rows) if (!ranOff(r, width, height) && (b == null || r.objective < b.objective)) b = r;
		return b;
	}

	/** A warning when the lowest objective is a cell that ran off (null otherwise), naming the cell. */
	public static String ranOffWarning(final List<Row> rows, final double width, final double height) {
		final Row low = best(rows);
		if (low == null || !ranOff(low, width, height)) return null;
		final Row s = bestSettled(rows, width, height);
		final String why = outside(low, width, height) ? "its centre is more than a tile outside the tile" :
			"its K displaces no pixel of the tile by " + FLAT_PX + " px";
		return String.format(Locale.ROOT, "offset sweep: the lowest objective (D %.4f px at dx=%s dy=%s, K = %.3g " +
			"px^-2, centre %.0f, %.0f) ran off: %s, so it is no lens; %s", low.d, NumberText.integerOrShortest(low.dx),
			NumberText.integerOrShortest(low.dy), low.k, low.xc, low.yc, why, s == null ? "every cell ran off" : String
				.format(Locale.ROOT, "the best cell that did not is dx=%s dy=%s (D %.4f px, K = %.3g px^-2)", NumberText
					.integerOrShortest(s.dx), NumberText.integerOrShortest(s.dy), s.d, s.k));
	}

	/** The cell with the lowest objective. */
	public static Row best(final List<Row> rows) {
		Row b = null;
		for (final Row r : rows) if (b == null || r.objective < b.objective) b = r;
		return b;
	}
}
