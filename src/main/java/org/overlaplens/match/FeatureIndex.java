package org.overlaplens.match;

import java.util.List;

import org.overlaplens.sift.Feature;

/**
 * One tile's features in flat arrays (positions, descriptors back to back) with a spatial grid, so a
 * window search touches only the few cells around a predicted position instead of every feature.
 * Build it once per tile and reuse it for all pairs; the grid for a cell size is built on first use.
 */
public final class FeatureIndex {

	public static final int DESCRIPTOR_LENGTH = 128;

	final int n;
	final double[] x, y;
	final byte[] descriptors;
	private static final int MAX_CELLS = 1 << 22;
	/** Grids by requested cell size (the translation estimate and the matcher use different ones). */
	private final java.util.Map<Double, Grid> grids = new java.util.HashMap<>();

	public FeatureIndex(final List<Feature> features) {
		n = features.size();
		x = new double[n];
		y = new double[n];
		descriptors = new byte[n * DESCRIPTOR_LENGTH];
		for (int i = 0; i < n; i++) {
			final Feature f = features.get(i);
			if (f.descriptor.length != DESCRIPTOR_LENGTH)
				throw new IllegalArgumentException("feature " + i + " has a descriptor of " + f.descriptor.length +
					" values, expected 128");
			if (!Double.isFinite(f.x) || !Double.isFinite(f.y))
				throw new IllegalArgumentException("feature " + i + " is at (" + f.x + ", " + f.y + ")");
			x[i] = f.x;
			y[i] = f.y;
			System.arraycopy(f.descriptor, 0, descriptors, i * DESCRIPTOR_LENGTH, DESCRIPTOR_LENGTH);
		}
	}

	public int size() {
		return n;
	}

	public double x(final int i) {
		return x[i];
	}

	public double y(final int i) {
		return y[i];
	}

	/**
	 * Squared descriptor distance between feature i of this index and feature j of another, or a value
	 * above bound as soon as the partial sum exceeds it (early exit; the exact value is then not needed).
	 */
	int distanceSquared(final int i, final FeatureIndex other, final int j, final int bound) {
		return distanceSquared(descriptors, i, other.descriptors, j, bound);
	}

	/** Same for descriptor i of array a and j of array b. */
	static int distanceSquared(final byte[] a, final int i, final byte[] b, final int j, final int bound) {
		int p = i * DESCRIPTOR_LENGTH, q = j * DESCRIPTOR_LENGTH;
		int sum = 0;
		for (int chunk = 0; chunk < 8; chunk++) {
			for (int k = 0; k < 16; k++) {
				final int d = (a[p++] & 0xff) - (b[q++] & 0xff);
				sum += d * d;
			}
			if (sum > bound) return sum;
		}
		return sum;
	}

	/** The grid with this cell size, built on first use and kept. */
	synchronized Grid grid(final double cell) {
		return grids.computeIfAbsent(cell, Grid::new);
	}

	/**
	 * Features bucketed by cell (counting sort, so within a cell they stay in index order and every search
	 * visits candidates in a fixed order).
	 */
	final class Grid {

		final double requested, cell, minX, minY;
		final int cols, rows;
		final int[] start, order;
		/** Positions and descriptors in cell order (cache-friendly scans of neighbouring cells). */
		final double[] sx, sy;
		final byte[] sd;

		Grid(final double cell) {
			if (!(cell > 0)) throw new IllegalArgumentException("grid cell must be positive");
			requested = cell;
			double mx = Double.POSITIVE_INFINITY, my = mx, Mx = Double.NEGATIVE_INFINITY, My = Mx;
			for (int i = 0; i < n; i++) {
				mx = Math.min(mx, x[i]);
				my = Math.min(my, y[i]);
				Mx = Math.max(Mx, x[i]);
				My = Math.max(My, y[i]);
			}
			if (n == 0) mx = my = Mx = My = 0;
			minX = mx;
			minY = my;
			// at most 4M cells: coarser cells only cost time, never a missed candidate. The square-root guess
			// alone left 10^8 and more cells (and an int overflow of cols) for features spread along a line
			// far longer than 4M cells, hence the doubling; an infinite spread (|x| near 1e308) gets one cell.
			double size = Math.max(cell, Math.sqrt((Mx - mx + cell) * (My - my + cell) / MAX_CELLS));
			while (!(span(Mx - mx, size) * span(My - my, size) <= MAX_CELLS) && size < Double.MAX_VALUE)
				size *= 2;
			this.cell = size;
			cols = (int) span(Mx - mx, size);
			rows = (int) span(My - my, size);
			start = new int[cols * rows + 1];
			final int[] cellOf = new int[n];
			for (int i = 0; i < n; i++) {
				cellOf[i] = cellIndex(col(x[i]), row(y[i]));
				start[cellOf[i] + 1]++;
			}
			for (int c = 0; c < cols * rows; c++) start[c + 1] += start[c];
			final int[] fill = start.clone();
			order = new int[n];
			for (int i = 0; i < n; i++) order[fill[cellOf[i]]++] = i;
			sx = new double[n];
			sy = new double[n];
			sd = new byte[n * DESCRIPTOR_LENGTH];
			for (int k = 0; k < n; k++) {
				final int i = order[k];
				sx[k] = x[i];
				sy[k] = y[i];
				System.arraycopy(descriptors, i * DESCRIPTOR_LENGTH, sd, k * DESCRIPTOR_LENGTH, DESCRIPTOR_LENGTH);
			}
		}

		/** Cells along an extent: floor(extent / c) + 1 (1 for an infinite extent and cell). */
		private double span(final double extent, final double c) {
			final double k = Math.floor(extent / c) + 1;
			return k == k ? k : 1;
		}

		int col(final double px) {
			return clamp((int) Math.floor((px - minX) / cell), cols);
		}

		int row(final double py) {
			return clamp((int) Math.floor((py - minY) / cell), rows);
		}

		int cellIndex(final int c, final int r) {
			return r * cols + c;
		}

		private int clamp(final int v, final int size) {
			return v < 0 ? 0 : v >= size ? size - 1 : v;
		}

		/** False when the square [px-r, px+r] x [py-r, py+r] misses the grid's bounding box entirely. */
		boolean touches(final double px, final double py, final double r) {
			return px + r >= minX && py + r >= minY && px - r <= minX + cols * cell && py - r <= minY + rows * cell;
		}
	}
}
