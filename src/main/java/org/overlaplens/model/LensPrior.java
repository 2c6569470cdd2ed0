package org.overlaplens.model;

import org.overlaplens.OverlapLensException;

/**
 * An earlier lens calibration of the camera ({@code --prior FILE}, issue 30): a correction raw -> corrected (as
 * estimate writes one) over its own frame, and {@link #onTile} its polynomial on the montage's tiles, which the
 * fit then updates by a regularised deviation ({@link PriorDeviationModel}).
 * <p>
 * A calibration frame larger than the tile is mapped as synth --distortion maps a real calibration (docs/cli.md):
 * the tile is the frame scaled by s = frameWidth / width (binned), x_frame = s x_tile, and
 * C_t(x) = C(s x) / s; the frame and the tile must have the same aspect ratio (within {@link #ASPECT_TOLERANCE}),
 * since the montage's tiles are the camera's frames, binned, and a crop of the frame is not known. The map is then
 * fitted by a polynomial of {@link #degree} (degrees 0..d by least squares on a 41 x 41 grid) whose affine part
 * is dropped: a lens correction is defined up to an affine, which the tile placements absorb.
 */
public final class LensPrior {

	/** |aspect(frame) / aspect(tile) - 1| above this refuses the prior. */
	public static final double ASPECT_TOLERANCE = 0.01;
	/** Grid points per axis of the polynomial fit and of its approximation error. */
	static final int GRID = 41;

	/** The file (as the user named it) and what it held: "render", "trakem2" or "result". */
	public final String source, kind;
	/** The correction over its frame, raw -> corrected frame pixels. */
	private final PointMap frameMap;
	public final int frameWidth, frameHeight, degree;

	public LensPrior(final String source, final String kind, final PointMap frameMap, final int frameWidth,
		final int frameHeight, final int degree)
	{
		this.source = source;
		this.kind = kind;
		this.frameMap = frameMap;
		this.frameWidth = frameWidth;
		this.frameHeight = frameHeight;
		this.degree = Math.max(2, degree);
	}

	/** The prior's correction on width x height tiles, a polynomial without its affine part. */
	public Mapped onTile(final int width, final int height) {
		final double fa = (double) frameWidth / frameHeight, ta = (double) width / height;
		if (!(Math.abs(fa / ta - 1) <= ASPECT_TOLERANCE)) throw OverlapLensException.inFile(source, String.format(
			java.util.Locale.ROOT, "the prior's %dx%d frame does not fit the %dx%d px tiles (aspect %.3f, not %.3f): a " +
				"calibration applies to tiles that are its camera's frames, binned or not", frameWidth, frameHeight, width,
			height, fa, ta));
		final double s = (double) frameWidth / width;
		final PointMap tile = (x, y, out) -> {
			frameMap.apply(s * x, s * y, out);
			out[0] /= s;
			out[1] /= s;
		};
		final PolynomialModel p = fit(tile, width, height, degree);
		final FieldError e = FieldError.of(p, tile, width, height, GRID);
		if (!(e.max < LensModel.MAX_SHIFT * Math.max(width, height))) throw OverlapLensException.inFile(source,
			"the prior's correction is no lens correction on these tiles (it moves pixels by more than half the tile)");
		return new Mapped(this, p, e.rms, e.max);
	}

	/** The prior on the tiles: its polynomial and how closely that follows the prior (modulo affine, px). */
	public static final class Mapped {
		public final LensPrior prior;
		public final PolynomialModel polynomial;
		public final double approximationRms, approximationMax;

		Mapped(final LensPrior prior, final PolynomialModel polynomial, final double rms, final double max) {
			this.prior = prior;
			this.polynomial = polynomial;
			this.approximationRms = rms;
			this.approximationMax = max;
		}
	}

	/**
	 * Least squares of the displacement map(x) - x by the monomials of degree 0..d in PolynomialModel's normalised
	 * coordinates; the degree 0 and 1 coefficients (the affine) are dropped.
	 */
	static PolynomialModel fit(final PointMap map, final int width, final int height, final int degree) {
		final double mx = 0.5 * width, my = 0.5 * height, r = 0.5 * width;
		final int n = (degree + 1) * (degree + 2) / 2;
		final int[] ex = new int[n], ey = new int[n];
		for (int s = 0, t = 0; s <= degree; s++) for (int j = 0; j <= s; j++, t++) {
			ex[t] = s - j;
			ey[t] = j;
		}
		final double[][] a = new double[n][n + 2];
		final double[] o = new double[2], m = new double[n];
		for (final double[] p : FieldError.grid(width, height, GRID)) {
			map.apply(p[0], p[1], o);
			final double X = (p[0] - mx) / r, Y = (p[1] - my) / r, dx = (o[0] - p[0]) / r, dy = (o[1] - p[1]) / r;
			for (int t = 0; t < n; t++) m[t] = Math.pow(X, ex[t]) * Math.pow(Y, ey[t]);
			for (int t = 0; t < n; t++) {
				for (int u = 0; u < n; u++) a[t][u] += m[t] * m[u];
				a[t][n] += m[t] * dx;
				a[t][n + 1] += m[t] * dy;
			}
		}
		solve(a, n);
		final int terms = PolynomialModel.termCount(degree);
		final double[] c = new double[2 * terms];
		for (int t = 3; t < n; t++) {
			c[t - 3] = a[t][n];
			c[t - 3 + terms] = a[t][n + 1];
		}
		return new PolynomialModel(width, height, degree, c);
	}

	/** Gauss-Jordan with partial pivoting on [A | B] (n x n, two right-hand sides); the solution replaces B. */
	private static void solve(final double[][] a, final int n) {
		for (int c = 0; c < n; c++) {
			int piv = c;
			for (int i = c + 1; i < n; i++) if (Math.abs(a[i][c]) > Math.abs(a[piv][c])) piv = i;
			final double[] t = a[c];
			a[c] = a[piv];
			a[piv] = t;
			if (a[c][c] == 0) throw new IllegalStateException("singular polynomial fit");
			for (int i = 0; i < n; i++) if (i != c) {
				final double f = a[i][c] / a[c][c];
				if (f != 0) for (int j = c; j < n + 2; j++) a[i][j] -= f * a[c][j];
			}
		}
		for (int i = 0; i < n; i++) {
			a[i][n] /= a[i][i];
			a[i][n + 1] /= a[i][i];
		}
	}
}
