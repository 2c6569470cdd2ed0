package org.overlaplens.fit;

import org.overlaplens.model.FieldError;
import org.overlaplens.model.LensModel;

/**
 * The standard error of the correction's displacement over the whole tile, modulo an affine: the fit's
 * parameter covariance C (sigma^2 (J^T J)^-1, model block) propagated linearly through the displacement
 * field, var(u(x)) = D(x) C D(x)^T with D(x) = d u(x) / d parameters ({@link LensModel#parameterJacobian}).
 * A lens correction is defined up to an affine (the tile placements absorb it), so each parameter
 * direction's displacement field has its least-squares affine over the grid projected out first; what is
 * left is the part of the uncertainty a user sees after any affine alignment. Linearised: honest while the
 * errors are small against the model's curvature (a standard error of a few px is a warning, not a number).
 * Directions the data do not constrain at all (dropped by {@link Covariance}'s pseudo-inverse) add nothing
 * here; the condition-number warning names them.
 * <p>
 * The smooth field's penalised fit is biased ({@link PenaltyBias}): for it the uncertainty is the root mean
 * square error, sqrt(variance + |D(x) b|^2) at each grid point, b the estimated bias of the parameters, its
 * displacement modulo the same affine; {@link #biasRms} and {@link #biasMax} are the bias's share.
 */
public final class CorrectionUncertainty {

	/** Grid points per side over the tile, pixel centres of the first to the last row and column. */
	public static final int GRID = 41;

	/** Root mean square and largest standard error of the 2-D displacement over the grid (px). */
	public final double rms, max;
	/** Root mean square and largest estimated bias over the grid (px): 0 unless the fit was penalised. */
	public final double biasRms, biasMax;
	/** The standard error's rms and max alone (px): {@link #rms}, {@link #max} without the bias. */
	public final double seRms, seMax;
	/** Whether a penalty's bias is included (result.json names it only then). */
	public final boolean includesBias;
	/** Grid points across and down. */
	public final int nx, ny;
	/** The standard error at each grid point (px), row-major (iy * nx + ix), for the report's map. */
	private final double[] perPoint;

	private CorrectionUncertainty(final double rms, final double max, final double seRms, final double seMax,
		final double biasRms, final double biasMax, final boolean includesBias, final int nx, final int ny,
		final double[] perPoint)
	{
		this.seRms = seRms;
		this.seMax = seMax;
		this.rms = rms;
		this.max = max;
		this.biasRms = biasRms;
		this.biasMax = biasMax;
		this.includesBias = includesBias;
		this.nx = nx;
		this.ny = ny;
		this.perPoint = perPoint;
	}

	/** The standard error at each grid point (px), row-major (iy * nx + ix); a copy. */
	public double[] perPoint() {
		return perPoint.clone();
	}

	/**
	 * @param model the fitted correction
	 * @param inverse (J^T J)^-1 over the fit's parameters, the model's normalised parameters first (at least
	 *          parameterCount() square; the placements' rows and columns after them are ignored)
	 * @param sigma2 the residual variance per coordinate that scales it into the covariance (px^2)
	 */
	public static CorrectionUncertainty of(final LensModel model, final double[][] inverse, final double sigma2) {
		return of(model, inverse, sigma2, null);
	}

	/**
	 * As {@link #of(LensModel, double[][], double)}, with a penalised fit's bias folded in (null: none).
	 */
	static CorrectionUncertainty of(final LensModel model, final double[][] inverse, final double sigma2,
		final PenaltyBias bias)
	{
		final int p = model.parameterCount();
		final double[] gx = axis(model.width, GRID), gy = axis(model.height, GRID);
		final int g = gx.length * gy.length;
		// per parameter, its displacement field over the grid: x components then y components
		final double[][] fx = new double[p][g], fy = new double[p][g];
		final double[] dx = new double[p], dy = new double[p];
		for (int iy = 0, k = 0; iy < gy.length; iy++) for (int ix = 0; ix < gx.length; ix++, k++) {
			model.parameterJacobian(gx[ix], gy[iy], dx, dy);
			for (int j = 0; j < p; j++) {
				fx[j][k] = dx[j];
				fy[j][k] = dy[j];
			}
		}
		final AffineBasis basis = new AffineBasis(gx, gy);
		for (int j = 0; j < p; j++) {
			basis.removeAffine(fx[j]);
			basis.removeAffine(fy[j]);
		}
		double sum = 0, max = 0, bSum = 0, bMax = 0, vSum = 0, vMax = 0;
		final double[] each = new double[g];
		for (int k = 0; k < g; k++) {
			double v = 0;
			for (int a = 0; a < p; a++) for (int b = 0; b < p; b++)
				v += (fx[a][k] * fx[b][k] + fy[a][k] * fy[b][k]) * inverse[a][b];
			v = Math.max(0, v * sigma2);
			vSum += v;
			vMax = Math.max(vMax, v);
			if (bias != null) {
				// the bias's displacement here (modulo the affine, as fx and fy are)
				double bx = 0, by = 0;
				for (int a = 0; a < p; a++) {
					bx += fx[a][k] * bias.bias[a];
					by += fy[a][k] * bias.bias[a];
				}
				final double b2 = bx * bx + by * by;
				bSum += b2;
				bMax = Math.max(bMax, b2);
				v += b2;
			}
			sum += v;
			max = Math.max(max, v);
			each[k] = Math.sqrt(v);
		}
		return new CorrectionUncertainty(Math.sqrt(sum / g), Math.sqrt(max), Math.sqrt(vSum / g), Math.sqrt(vMax),
			Math.sqrt(bSum / g), Math.sqrt(bMax), bias != null, gx.length, gy.length, each);
	}

	/**
	 * The rms length over the grid of the difference between two corrections' displacements after its own
	 * least-squares affine is removed: how far apart they are for a user (the measure this uncertainty
	 * predicts, against the true correction).
	 */
	public static double affineFreeRms(final LensModel a, final LensModel b) {
		return FieldError.of(a, b, a.width, a.height, GRID).rms;
	}

	/**
	 * The size of a correction for a user: {rms, max} over the grid of the length of its displacement
	 * u(x) = model(x) - x after its own least-squares affine is removed (px). The quantity whose standard
	 * error {@link #of} reports, so the two compare directly ({@link Verdict}).
	 */
	public static double[] affineFreeSize(final LensModel model) {
		final FieldError e = FieldError.of(model, (x, y, out) -> {
			out[0] = x;
			out[1] = y;
		}, model.width, model.height, GRID);
		return new double[] { e.rms, e.max };
	}

	/** n points from the first pixel centre (0) to the last (size - 1). */
	static double[] axis(final int size, final int n) {
		final double[] v = new double[n];
		for (int i = 0; i < n; i++) v[i] = (double) i * (size - 1) / (n - 1);
		return v;
	}

	/** An orthonormal basis of {1, x, y} over the grid (Gram-Schmidt), to project a scalar field on. */
	private static final class AffineBasis {

		private final double[][] e = new double[3][];

		AffineBasis(final double[] gx, final double[] gy) {
			final int g = gx.length * gy.length;
			final double[][] v = new double[3][g];
			final double cx = 0.5 * (gx[0] + gx[gx.length - 1]), cy = 0.5 * (gy[0] + gy[gy.length - 1]);
			for (int iy = 0, k = 0; iy < gy.length; iy++) for (int ix = 0; ix < gx.length; ix++, k++) {
				v[0][k] = 1;
				v[1][k] = gx[ix] - cx; // centred: keeps the Gram-Schmidt well conditioned
				v[2][k] = gy[iy] - cy;
			}
			for (int i = 0; i < 3; i++) {
				final double[] u = v[i];
				for (int j = 0; j < i; j++) subtract(u, e[j], dot(u, e[j]));
				final double n = Math.sqrt(dot(u, u));
				for (int k = 0; k < g; k++) u[k] /= n;
				e[i] = u;
			}
		}

		/** f minus its least-squares affine over the grid, in place. */
		void removeAffine(final double[] f) {
			for (final double[] u : e) subtract(f, u, dot(f, u));
		}

		private static double dot(final double[] a, final double[] b) {
			double s = 0;
			for (int k = 0; k < a.length; k++) s += a[k] * b[k];
			return s;
		}

		private static void subtract(final double[] a, final double[] b, final double c) {
			for (int k = 0; k < a.length; k++) a[k] -= c * b[k];
		}
	}
}
