package org.overlaplens.model;

/**
 * How far a lens correction is from the true field over the whole tile, modulo an affine map (a lens
 * correction is defined up to one: it trades exactly against the tile placements). On an n x n grid of
 * points spanning the tile's pixel centres, the differences d = correction(x) - truth(x) get their
 * least-squares affine fit d ~ A x + t removed; what is left is reported as rms and largest length, px.
 * (Modulo an affine added to the correction; for the near-identity affines of real tile placements the
 * same, to first order, as an affine applied after it.)
 * Also the affine fit itself, which {@link CalibrationField} uses to take the affine out of a field.
 */
public final class FieldError {

	/** The grid of the benchmark (issue 15): 41 x 41 points. */
	public static final int GRID = 41;

	public final double rms, max;
	public final int grid;

	private FieldError(final double rms, final double max, final int grid) {
		this.rms = rms;
		this.max = max;
		this.grid = grid;
	}

	/** The error of {@code correction} against {@code truth} over a width x height tile, on a {@link #GRID} grid. */
	public static FieldError of(final PointMap correction, final PointMap truth, final int width, final int height) {
		return of(correction, truth, width, height, GRID);
	}

	public static FieldError of(final PointMap correction, final PointMap truth, final int width, final int height,
		final int n)
	{
		final double[][] pts = grid(width, height, n);
		final double[][] d = new double[pts.length][2];
		final double[] a = new double[2], b = new double[2];
		for (int i = 0; i < pts.length; i++) {
			correction.apply(pts[i][0], pts[i][1], a);
			truth.apply(pts[i][0], pts[i][1], b);
			d[i][0] = a[0] - b[0];
			d[i][1] = a[1] - b[1];
		}
		final double[][] affine = affineFit(pts, d);
		double s = 0, max = 0;
		for (int i = 0; i < pts.length; i++) {
			final double rx = d[i][0] - evaluate(affine[0], pts[i]), ry = d[i][1] - evaluate(affine[1], pts[i]);
			final double r2 = rx * rx + ry * ry;
			s += r2;
			max = Math.max(max, Math.sqrt(r2));
		}
		return new FieldError(Math.sqrt(s / pts.length), max, n);
	}

	/**
	 * The least-squares affine of a map's displacement, map(x) - x, on the n x n {@link #grid}: the part that
	 * "modulo an affine" takes out of a correction (the tile placements absorb it).
	 */
	public static double[][] displacementAffine(final PointMap map, final int width, final int height, final int n) {
		final double[][] pts = grid(width, height, n), d = new double[pts.length][2];
		final double[] c = new double[2];
		for (int k = 0; k < pts.length; k++) {
			map.apply(pts[k][0], pts[k][1], c);
			d[k][0] = c[0] - pts[k][0];
			d[k][1] = c[1] - pts[k][1];
		}
		return affineFit(pts, d);
	}

	/** n x n points from pixel centre (0, 0) to (width - 1, height - 1), row-major. */
	public static double[][] grid(final int width, final int height, final int n) {
		if (n < 2) throw new IllegalArgumentException("the grid needs at least 2 x 2 points");
		final double[][] p = new double[n * n][];
		for (int j = 0, i = 0; j < n; j++) for (int k = 0; k < n; k++, i++)
			p[i] = new double[] { (width - 1) * (double) k / (n - 1), (height - 1) * (double) j / (n - 1) };
		return p;
	}

	/**
	 * Least-squares affine fit of values v (two per point) at points p: {{a, b, c}, {d, e, f}} with
	 * v.x ~ a x + b y + c, v.y ~ d x + e y + f. Solved in coordinates centred on the points' mean and scaled
	 * by their spread, so a 12288 px tile is as well conditioned as a small one.
	 */
	public static double[][] affineFit(final double[][] p, final double[][] v) {
		final int n = p.length;
		double mx = 0, my = 0;
		for (final double[] q : p) {
			mx += q[0] / n;
			my += q[1] / n;
		}
		double sc = 0;
		for (final double[] q : p) sc = Math.max(sc, Math.max(Math.abs(q[0] - mx), Math.abs(q[1] - my)));
		if (sc == 0) sc = 1;
		final double[][] m = new double[3][3];
		final double[][] r = new double[2][3];
		for (int i = 0; i < n; i++) {
			final double[] f = { (p[i][0] - mx) / sc, (p[i][1] - my) / sc, 1 };
			for (int a = 0; a < 3; a++) {
				for (int b = 0; b < 3; b++) m[a][b] += f[a] * f[b];
				r[0][a] += f[a] * v[i][0];
				r[1][a] += f[a] * v[i][1];
			}
		}
		final double[][] out = new double[2][];
		for (int c = 0; c < 2; c++) {
			final double[] s = solve3(m, r[c]);
			// back to pixel coordinates: s0 (x - mx)/sc + s1 (y - my)/sc + s2
			out[c] = new double[] { s[0] / sc, s[1] / sc, s[2] - (s[0] * mx + s[1] * my) / sc };
		}
		return out;
	}

	/** a x + b y + c for coefficients {a, b, c}. */
	public static double evaluate(final double[] abc, final double[] p) {
		return abc[0] * p[0] + abc[1] * p[1] + abc[2];
	}

	/** Cramer's rule on a symmetric positive definite 3 x 3 system (the grid's, never singular for n >= 2). */
	private static double[] solve3(final double[][] m, final double[] r) {
		final double det = det3(m[0], m[1], m[2]);
		final double[] s = new double[3];
		for (int c = 0; c < 3; c++) {
			final double[][] k = new double[3][3];
			for (int i = 0; i < 3; i++) for (int j = 0; j < 3; j++) k[i][j] = j == c ? r[i] : m[i][j];
			s[c] = det3(k[0], k[1], k[2]) / det;
		}
		return s;
	}

	private static double det3(final double[] a, final double[] b, final double[] c) {
		return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
	}
}
