package org.overlaplens.synth;

/**
 * A Voronoi tessellation with one jittered seed per lattice cell of size L. A query sets {@link #edge}
 * to the distance (px of the input frame) to the nearest cell boundary, capped at {@code cutoff},
 * and {@link #tone} to the cell's tone in [-1, 1], blended with the neighbour's across the boundary
 * so the function stays continuous. The 3x3 seeds around the last lattice cell are cached, since
 * consecutive samples mostly fall in the same cell. Not thread-safe: one per thread (in a sampler).
 */
final class VoronoiCells {

	private final double cellSize, inv, cutoff;
	private final long salt;
	private final double[] px = new double[9], py = new double[9], tones = new double[9], d = new double[9];
	private int cx = Integer.MIN_VALUE, cy = Integer.MIN_VALUE;
	double edge, tone;

	VoronoiCells(final double cellSize, final double cutoff, final long salt) {
		this.cellSize = cellSize;
		this.cutoff = cutoff;
		this.inv = 1 / cellSize;
		this.salt = salt;
	}

	private void load(final int cx, final int cy) {
		this.cx = cx;
		this.cy = cy;
		int k = 0;
		for (int j = -1; j <= 1; j++) for (int i = -1; i <= 1; i++, k++) {
			final long h = LatticeNoise.cell(cx + i, cy + j, salt);
			px[k] = (cx + i + 0.12 + 0.76 * LatticeNoise.unit(h, 0)) * cellSize;
			py[k] = (cy + j + 0.12 + 0.76 * LatticeNoise.unit(h, 16)) * cellSize;
			tones[k] = 2 * LatticeNoise.unit(h, 32) - 1;
		}
	}

	void query(final double x, final double y) {
		final int qx = (int) Math.floor(x * inv), qy = (int) Math.floor(y * inv);
		if (qx != cx || qy != cy) load(qx, qy);
		int best = 0;
		double d1 = Double.MAX_VALUE;
		for (int k = 0; k < 9; k++) {
			final double dx = x - px[k], dy = y - py[k], dk = dx * dx + dy * dy;
			d[k] = dk;
			if (dk < d1) {
				d1 = dk;
				best = k;
			}
		}
		// distance to the bisector with seed k is (d_k^2 - d_1^2) / (2 |p_k - p_1|); it can only be
		// below the cutoff when d_k < d_1 + 2 cutoff (triangle inequality)
		final double r1 = Math.sqrt(d1) + 2 * cutoff;
		final double reach = r1 * r1;
		double e = cutoff;
		int near = -1;
		final double bx = px[best], by = py[best];
		for (int k = 0; k < 9; k++) {
			final double dk = d[k];
			if (k == best || dk >= reach) continue;
			final double lx = px[k] - bx, ly = py[k] - by;
			final double ek = (dk - d1) * 0.5 / Math.sqrt(lx * lx + ly * ly);
			if (ek < e) {
				e = ek;
				near = k;
			}
		}
		edge = e;
		final double t1 = tones[best];
		tone = near < 0 ? t1 : t1 + (tones[near] - t1) * 0.5 * (1 - e / cutoff);
	}
}
