package org.overlaplens.model;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class AffineFreeCorrectionTest {

	/** A division model of 2048 x 1536 px with ~40 px at the corners: its affine part is a ~1% scale. */
	private static final RadialDivisionModel LENS = RadialDivisionModel.division(2048, 1536, 2e-8, 1060, 740);

	@Test
	void theWrittenCorrectionHasNoAffinePartAndComposesBackToTheModel() {
		final AffineFreeCorrection c = AffineFreeCorrection.of(LENS, 2048, 1536);
		final double[] g = c.removed();
		assertTrue(Math.abs(c.areaScale() - 1) > 0.005, "the model's own affine part is a scale: " + c.areaScale());
		// C' keeps the pixel size and orientation: what is left of its affine part is second order
		final double[][] left = FieldError.displacementAffine(c, 2048, 1536, FieldError.GRID);
		for (final double[] row : left) {
			assertEquals(0, row[0], 1e-4);
			assertEquals(0, row[1], 1e-4);
		}
		// G o C' = C exactly (an affine after C'; FieldError, modulo an affine added, sees the difference between
		// the two only to second order: G's 1% times C's tens of px)
		final double[] a = new double[2], b = new double[2];
		for (final double[] p : FieldError.grid(2048, 1536, 7)) {
			c.apply(p[0], p[1], a);
			Affine2D.apply(g, a[0], a[1], a);
			LENS.apply(p[0], p[1], b);
			assertEquals(b[0], a[0], 1e-9);
			assertEquals(b[1], a[1], 1e-9);
		}
		assertEquals(0, FieldError.of(c, LENS, 2048, 1536).rms, 0.2);
	}

	@Test
	void theReferenceTileKeepsItsPlaceAndTheOthersTheirRelativeOffsets() {
		final AffineFreeCorrection c = AffineFreeCorrection.of(LENS, 2048, 1536);
		final double[] anchor = { 1, 0, 0, 1, 500, -30 };
		assertArrayEquals(anchor, c.placement(anchor, Affine2D.identity()), 1e-9);
		// a tile to the right of the reference: its corrected pixels land where G says, relative to the reference
		final double[] right = { 1, 0, 0, 1, 1843, 4 };
		final double[] m = c.placement(anchor, right), p = new double[2], q = new double[2];
		final double[] g = c.removed();
		final double[] u = { 100, 200 };
		// world of the tile's C'-pixel u: anchor(G^-1(right(G(u))))
		Affine2D.apply(g, u[0], u[1], p);
		Affine2D.apply(right, p[0], p[1], p);
		Affine2D.apply(Affine2D.invert(g), p[0], p[1], p);
		Affine2D.apply(anchor, p[0], p[1], p);
		Affine2D.apply(m, u[0], u[1], q);
		assertArrayEquals(p, q, 1e-9);
		// translations stay translations: the pixel size is kept in the layer
		assertEquals(1, m[0], 1e-12);
		assertEquals(0, m[1], 1e-12);
		assertEquals(0, m[2], 1e-12);
		assertEquals(1, m[3], 1e-12);
	}
}
