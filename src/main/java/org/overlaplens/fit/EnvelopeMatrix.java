package org.overlaplens.fit;

import java.util.Arrays;

/**
 * A symmetric matrix in envelope (skyline, profile) storage: of row i only the columns first[i] .. i of its lower
 * triangle are kept, row after row in one array. The Cholesky factor L (A = L L^T) has the same envelope (no fill
 * outside it), so it is computed in place; with the rows ordered by reverse Cuthill-McKee
 * ({@link ReverseCuthillMcKee}) the envelope of a tile graph's normal matrix is a band about as wide as the
 * montage's shorter side. Costs: factorisation sum_i (i - first[i])^2, a solve twice the stored entries.
 * {@link #selectedInverse} gives the entries of A^-1 inside the envelope (Takahashi's recursion) at the cost of a
 * factorisation: the diagonal, and every entry of the full rows (first = 0) put last, such as a lens model's.
 */
final class EnvelopeMatrix {

	final int size;
	/** Per row, the first stored column and where the row starts in values (values[start[i] + j - first[i]]). */
	private final int[] first, start;
	final double[] values;

	EnvelopeMatrix(final int[] first) {
		size = first.length;
		this.first = first.clone();
		start = new int[size + 1];
		for (int i = 0; i < size; i++) {
			if (first[i] < 0 || first[i] > i) throw new IllegalArgumentException("row " + i + " starts at " + first[i]);
			start[i + 1] = start[i] + i - first[i] + 1;
		}
		values = new double[start[size]];
	}

	private EnvelopeMatrix(final EnvelopeMatrix o) {
		size = o.size;
		first = o.first;
		start = o.start;
		values = o.values.clone();
	}

	/** A copy of the structure and the values. */
	EnvelopeMatrix copy() {
		return new EnvelopeMatrix(this);
	}

	/** Stored entries (the envelope's size, the fill of the factor). */
	int stored() {
		return values.length;
	}

	int first(final int i) {
		return first[i];
	}

	/** Where entry (i, j), j <= i, is stored; -1 outside the envelope. */
	int index(final int i, final int j) {
		return j < first[i] ? -1 : start[i] + j - first[i];
	}

	/** values[rowBase(i) + j] is entry (i, j) for first(i) <= j <= i (the loops' way to {@link #index}). */
	int rowBase(final int i) {
		return start[i] - first[i];
	}

	/** Entry (i, j) (either triangle); 0 outside the envelope. */
	double get(final int i, final int j) {
		final int k = i >= j ? index(i, j) : index(j, i);
		return k < 0 ? 0 : values[k];
	}

	void setZero() {
		Arrays.fill(values, 0);
	}

	/** y = A x. */
	void multiply(final double[] x, final double[] y) {
		Arrays.fill(y, 0);
		for (int i = 0; i < size; i++) {
			final int f = first[i], s = start[i] - f;
			double sum = 0;
			final double xi = x[i];
			for (int j = f; j < i; j++) {
				final double a = values[s + j];
				sum += a * x[j];
				y[j] += a * xi;
			}
			y[i] += sum + values[s + i] * xi;
		}
	}

	/**
	 * Overwrites this matrix by its Cholesky factor L (lower, A = L L^T). False (the values then undefined) when A
	 * is not numerically positive definite.
	 */
	boolean factor() {
		final double[] v = values;
		for (int i = 0; i < size; i++) {
			final int fi = first[i], si = start[i] - fi;
			for (int j = fi; j <= i; j++) {
				final int fj = first[j], sj = start[j] - fj, from = Math.max(fi, fj);
				double s = v[si + j];
				for (int k = from; k < j; k++) s -= v[si + k] * v[sj + k];
				if (j < i) v[si + j] = s / v[sj + j];
				else {
					if (!(s > 0)) return false;
					v[si + i] = Math.sqrt(s);
				}
			}
		}
		return true;
	}

	/** With this matrix a factor ({@link #factor}): x = A^-1 b (x may be b). */
	void solve(final double[] b, final double[] x) {
		final double[] v = values;
		if (x != b) System.arraycopy(b, 0, x, 0, size);
		// L y = b
		for (int i = 0; i < size; i++) {
			final int f = first[i], s = start[i] - f;
			double t = x[i];
			for (int k = f; k < i; k++) t -= v[s + k] * x[k];
			x[i] = t / v[s + i];
		}
		// L^T x = y
		for (int i = size - 1; i >= 0; i--) {
			final int f = first[i], s = start[i] - f;
			final double xi = x[i] / v[s + i];
			x[i] = xi;
			for (int k = f; k < i; k++) x[k] -= v[s + k] * xi;
		}
	}

	/**
	 * With this matrix a factor: the entries of A^-1 inside the envelope, in a matrix of the same structure.
	 * Takahashi: Z = A^-1 satisfies Z L = L^-T (upper triangular, diagonal 1 / L_jj), so for i >= j
	 * Z_ij = (delta_ij / L_jj - sum_{k > j} Z_ik L_kj) / L_jj, and the sum runs over column j's entries of L only;
	 * for an envelope those pairs (i, k) lie inside the envelope again, so columns from the last to the first
	 * need nothing else.
	 */
	EnvelopeMatrix selectedInverse() {
		final EnvelopeMatrix z = new EnvelopeMatrix(first);
		final double[] l = values, zv = z.values;
		// column j's rows below the diagonal: every k > j with first[k] <= j
		final int[] rows = new int[size];
		for (int j = size - 1; j >= 0; j--) {
			int nr = 0;
			for (int k = j + 1; k < size; k++) if (first[k] <= j) rows[nr++] = k;
			final double ljj = l[start[j] + j - first[j]];
			// off-diagonal Z_ij, i in column j's rows (from the bottom: each needs Z_ik for rows k of the column)
			for (int u = nr - 1; u >= 0; u--) {
				final int i = rows[u];
				double s = 0;
				for (int w = 0; w < nr; w++) {
					final int k = rows[w];
					s += z.get(i, k) * l[start[k] + j - first[k]];
				}
				zv[z.index(i, j)] = -s / ljj;
			}
			double s = 0;
			for (int w = 0; w < nr; w++) {
				final int k = rows[w];
				s += zv[z.index(k, j)] * l[start[k] + j - first[k]];
			}
			zv[z.index(j, j)] = (1 / ljj - s) / ljj;
		}
		return z;
	}
}
