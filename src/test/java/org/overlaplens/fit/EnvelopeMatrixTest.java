package org.overlaplens.fit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.SplittableRandom;

import org.apache.commons.math3.linear.Array2DRowRealMatrix;
import org.apache.commons.math3.linear.LUDecomposition;
import org.apache.commons.math3.linear.RealMatrix;
import org.junit.jupiter.api.Test;

class EnvelopeMatrixTest {

	/** A random symmetric positive definite matrix with a ragged envelope and two full rows last. */
	private static double[][] dense(final int[] first, final long seed) {
		final int n = first.length;
		final SplittableRandom rnd = new SplittableRandom(seed);
		final double[][] a = new double[n][n];
		for (int i = 0; i < n; i++) for (int j = first[i]; j < i; j++) {
			if (rnd.nextDouble() < 0.3 && j > first[i]) continue; // zeros inside the envelope, as a tile graph has
			a[i][j] = a[j][i] = rnd.nextDouble() - 0.5;
		}
		for (int i = 0; i < n; i++) {
			double s = 0;
			for (int j = 0; j < n; j++) if (j != i) s += Math.abs(a[i][j]);
			a[i][i] = s + 0.1 + rnd.nextDouble();
		}
		return a;
	}

	private static int[] ragged() {
		final int n = 40;
		final int[] first = new int[n];
		for (int i = 0; i < n - 2; i++) first[i] = Math.max(0, i - 1 - (i * 7) % 6);
		return first; // rows n-2, n-1: full (a lens model's)
	}

	private static EnvelopeMatrix of(final double[][] a, final int[] first) {
		final EnvelopeMatrix e = new EnvelopeMatrix(first);
		for (int i = 0; i < a.length; i++) for (int j = first[i]; j <= i; j++) e.values[e.index(i, j)] = a[i][j];
		return e;
	}

	@Test
	void factorSolveAndSelectedInverseMatchTheDenseInverse() {
		final int[] first = ragged();
		final double[][] a = dense(first, 3);
		final int n = a.length;
		final RealMatrix inv = new LUDecomposition(new Array2DRowRealMatrix(a)).getSolver().getInverse();
		final EnvelopeMatrix e = of(a, first);
		final double[] x = new double[n], y = new double[n], b = new double[n];
		for (int i = 0; i < n; i++) x[i] = Math.sin(i + 1);
		e.multiply(x, y);
		for (int i = 0; i < n; i++) {
			double s = 0;
			for (int j = 0; j < n; j++) s += a[i][j] * x[j];
			assertEquals(s, y[i], 1e-12, "A x " + i);
		}
		final EnvelopeMatrix l = e.copy();
		assertTrue(l.factor());
		l.solve(y, b);
		for (int i = 0; i < n; i++) assertEquals(x[i], b[i], 1e-12, "A^-1 A x " + i);
		final EnvelopeMatrix z = l.selectedInverse();
		int checked = 0;
		for (int i = 0; i < n; i++) for (int j = first[i]; j <= i; j++) {
			assertEquals(inv.getEntry(i, j), z.get(i, j), 1e-12, "A^-1 at " + i + "," + j);
			checked++;
		}
		assertEquals(e.stored(), checked);
		// the full rows last: their whole block of the inverse, which a lens model's covariance needs
		assertEquals(inv.getEntry(n - 1, 0), z.get(0, n - 1), 1e-12);
	}

	@Test
	void aMatrixThatIsNotPositiveDefiniteIsRefused() {
		final int[] first = ragged();
		final double[][] a = dense(first, 5);
		a[7][7] = -1;
		assertFalse(of(a, first).copy().factor());
	}

	@Test
	void anEntryOutsideTheEnvelopeHasNoIndex() {
		final EnvelopeMatrix e = new EnvelopeMatrix(new int[] { 0, 0, 1, 0 });
		assertEquals(-1, e.index(2, 0));
		assertEquals(0, e.get(0, 2), 0);
		assertEquals(1 + 2 + 2 + 4, e.stored());
	}
}
