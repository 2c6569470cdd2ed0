package org.overlaplens.model;

import java.util.Map;

/**
 * A lens correction of one camera: maps distorted (raw) tile pixels to corrected tile pixels, with a
 * parameter vector the estimators vary. Parameters are normalised (radii in units of R = half the tile
 * width, the centre as an offset from the tile middle in half-tile units) so that every entry is of
 * order one and optimisers see a well-scaled problem; {@link #toJson()} reports the model's own units.
 * Instances are immutable; {@link #withParameters(double[])} makes a new one.
 */
public abstract class LensModel implements PointMap {

	/** Tile size in pixels. */
	public final int width, height;
	/** Tile middle and the normalisation radius R = width / 2. */
	protected final double mx, my, radius;
	protected final double[] p;

	protected LensModel(final int width, final int height, final double[] p) {
		if (width < 1 || height < 1) throw new IllegalArgumentException("tile size must be positive");
		this.width = width;
		this.height = height;
		this.mx = 0.5 * width;
		this.my = 0.5 * height;
		this.radius = 0.5 * width;
		this.p = p.clone();
	}

	/** The family name written as result.json model.type. */
	public abstract String type();

	/** Names of the normalised parameters, in vector order. */
	public abstract String[] parameterNames();

	public abstract LensModel withParameters(double[] parameters);

	/**
	 * The model's parameters in the units result.json reports (e.g. K in px^-2, centre in px); by default
	 * the parameters themselves, for families whose parameters are already in report units.
	 */
	public double[] reportValues() {
		return parameters();
	}

	/** d(reportValue_j) / d(parameter_j): the conversion is a per-parameter scale (for standard errors). */
	public double[] reportScale() {
		final double[] s = new double[parameterCount()];
		java.util.Arrays.fill(s, 1);
		return s;
	}

	/** Names in report units, matching {@link #reportValues()}. */
	public String[] reportNames() {
		return parameterNames();
	}

	/**
	 * d(corrected) / d(parameters) at the raw point: dx[j] = d u_x / d p_j, dy[j] = d u_y / d p_j.
	 */
	public abstract void parameterJacobian(double x, double y, double[] dx, double[] dy);

	/** d(corrected) / d(raw point), row-major {dux/dx, dux/dy, duy/dx, duy/dy}. */
	public abstract void pointJacobian(double x, double y, double[] j);

	/** model object of result.json (type, parameters in report units, tile_size). */
	public abstract Map<String, Object> toJson();

	public final int parameterCount() {
		return p.length;
	}

	public final double[] parameters() {
		return p.clone();
	}

	public final double parameter(final int i) {
		return p[i];
	}

	/** The identity correction of the same family (the "before" state). */
	public LensModel identity() {
		return withParameters(new double[p.length]);
	}

	/**
	 * Inverse map (corrected -> raw) by Newton's method on the 2-D map, started at the corrected point and
	 * kept inside a bracket (the tile grown by its own size on every side): a step that leaves the bracket
	 * or does not reduce the error is halved, so the iteration cannot jump to another branch of a folding
	 * map. Returns NaN when it does not converge.
	 */
	public void inverse(final double xu, final double yu, final double[] out) {
		inverse(xu, yu, xu, yu, out);
	}

	/** As {@link #inverse(double, double, double[])}, started from (x0, y0) (e.g. the observed raw point). */
	public void inverse(final double xu, final double yu, final double x0, final double y0, final double[] out) {
		final double lox = -width, hix = 2.0 * width, loy = -height, hiy = 2.0 * height;
		double x = Math.min(Math.max(x0, lox), hix), y = Math.min(Math.max(y0, loy), hiy);
		final double[] f = new double[2], j = new double[4];
		apply(x, y, f);
		double ex = f[0] - xu, ey = f[1] - yu, e2 = ex * ex + ey * ey;
		for (int it = 0; it < 60; it++) {
			if (e2 < 1e-22 * (1 + xu * xu + yu * yu)) break;
			pointJacobian(x, y, j);
			final double det = j[0] * j[3] - j[1] * j[2];
			if (!(Math.abs(det) > 1e-300)) break;
			final double sx = (j[3] * ex - j[1] * ey) / det, sy = (-j[2] * ex + j[0] * ey) / det;
			double t = 1;
			boolean moved = false;
			for (int h = 0; h < 40; h++, t *= 0.5) {
				final double nx = x - t * sx, ny = y - t * sy;
				if (nx < lox || nx > hix || ny < loy || ny > hiy) continue;
				apply(nx, ny, f);
				final double fx = f[0] - xu, fy = f[1] - yu, n2 = fx * fx + fy * fy;
				if (n2 < e2) {
					x = nx;
					y = ny;
					ex = fx;
					ey = fy;
					e2 = n2;
					moved = true;
					break;
				}
			}
			if (!moved) break;
		}
		if (e2 > 1e-12 * (1 + xu * xu + yu * yu)) {
			out[0] = Double.NaN;
			out[1] = Double.NaN;
			return;
		}
		out[0] = x;
		out[1] = y;
	}

	/**
	 * Null when the map is one-to-one and orientation-preserving over the tile, else what is wrong. The
	 * general check samples det(d corrected / d raw) on a 65 x 65 grid including the corners and edges;
	 * radial families add an exact check of the radial map up to the corner radius.
	 */
	public String foldProblem() {
		final double[] j = new double[4], o = new double[2];
		final int n = 64;
		double shift = 0;
		for (int iy = 0; iy <= n; iy++) for (int ix = 0; ix <= n; ix++) {
			final double x = (double) ix * width / n, y = (double) iy * height / n;
			pointJacobian(x, y, j);
			final double det = j[0] * j[3] - j[1] * j[2];
			if (!(det > 0)) return type() + " model folds inside the tile (Jacobian determinant " + det + " at (" +
				x + ", " + y + "))";
			apply(x, y, o);
			shift = Math.max(shift, Math.hypot(o[0] - x, o[1] - y));
		}
		// one-to-one but absurd (brown k1 = 50 spreads a 2048 px tile over 100,000 px): no camera lens does
		// that, and TrakEM2 would render a box that size for every patch
		if (!(shift <= MAX_SHIFT * Math.max(width, height))) return String.format(java.util.Locale.ROOT, "%s model " +
			"moves pixels by up to %.0f px, more than half the %d x %d px tile; that is no lens distortion",
			type(), shift, width, height);
		return null;
	}

	/**
	 * Largest correction, as a fraction of the tile's longer side, that is taken for a lens distortion: a
	 * division model short of its fold (K r^2 < 1, centre in the tile) moves the corners by up to ~0.35 of it.
	 */
	public static final double MAX_SHIFT = 0.5;

	/** Normalised coordinate of a raw x. */
	protected final double nx(final double x) {
		return (x - mx) / radius;
	}

	protected final double ny(final double y) {
		return (y - my) / radius;
	}
}
