package org.overlaplens.match;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.overlaplens.sift.Feature;

class FeatureIndexTest {

	private static List<Feature> at(final double... xy) {
		final List<Feature> fs = new ArrayList<>();
		for (int i = 0; i < xy.length; i += 2)
			fs.add(new Feature(xy[i], xy[i + 1], 2, 0, new byte[FeatureIndex.DESCRIPTOR_LENGTH]));
		return fs;
	}

	/** Every feature sits in the cell its position maps to. */
	private static void assertBucketed(final FeatureIndex f, final FeatureIndex.Grid g) {
		for (int i = 0; i < f.n; i++) {
			final int cell = g.cellIndex(g.col(f.x[i]), g.row(f.y[i]));
			boolean found = false;
			for (int k = g.start[cell]; k < g.start[cell + 1]; k++)
				found |= g.order[k] == i;
			assertTrue(found, "feature " + i + " not in its cell " + cell);
		}
	}

	@Test
	void aLongThinSpreadKeepsTheGridAtMost4MCells() {
		// one row of features 1e12 and 1e15 px long: the square-root cell guess gave 6.5e8 cells (2.6 GB) and an
		// int overflow of the column count
		for (final double far : new double[] { 1e12, 1e15, 1e300 }) {
			final FeatureIndex f = new FeatureIndex(at(0, 0, 17, 0, far, 0, far / 2, 3));
			final FeatureIndex.Grid g = f.grid(10);
			assertTrue(g.cols >= 1 && g.rows >= 1 && (long) g.cols * g.rows <= 1 << 22, g.cols + " x " + g.rows);
			assertBucketed(f, g);
		}
		final FeatureIndex wide = new FeatureIndex(at(-Double.MAX_VALUE, 0, Double.MAX_VALUE, 0));
		final FeatureIndex.Grid g = wide.grid(10);
		assertEquals(1, (long) g.cols * g.rows, "an infinite extent: one cell");
		assertBucketed(wide, g);
	}

	@Test
	void cellBoundsAndOutsidePositionsClampIntoTheGrid() {
		final FeatureIndex f = new FeatureIndex(at(0, 0, Math.nextDown(10.0), 0, 10, -0.0, 95, 95));
		final FeatureIndex.Grid g = f.grid(10);
		assertEquals(0, g.col(Math.nextDown(10.0)));
		assertEquals(1, g.col(10));
		assertEquals(0, g.col(-0.0));
		assertEquals(0, g.col(-1e300));
		assertEquals(g.cols - 1, g.col(1e300));
		assertEquals(0, g.col(Double.NaN));
		assertEquals(g.rows - 1, g.row(Double.POSITIVE_INFINITY));
		assertBucketed(f, g);
	}

	@Test
	void nonFinitePositionsAreRefused() {
		assertThrows(IllegalArgumentException.class, () -> new FeatureIndex(at(0, 0, Double.NaN, 1)));
		assertThrows(IllegalArgumentException.class, () -> new FeatureIndex(at(Double.POSITIVE_INFINITY, 1)));
	}
}
