package org.overlaplens.model;

/**
 * A lens correction C split as C = G o C': G is the affine whose displacement, G(x) - x, is the least-squares
 * affine of C's displacement over the tile (the {@link FieldError#GRID} grid of pixel centres), and
 * C' = G^-1 o C is what is written into the tile (corrected.xml, render, undistort). A lens correction is
 * defined only up to an affine, which the tile placements absorb; C' keeps the tile's pixel size and
 * orientation on average (its own displacement has no affine part, to first order), and G goes into the
 * placements, so that the montage is the fitted one: world = placement o G o C'(raw pixel).
 */
public final class AffineFreeCorrection implements PointMap {

	private final PointMap correction;
	/** G and its inverse, {@link Affine2D} order. */
	private final double[] g, gInverse;

	private AffineFreeCorrection(final PointMap correction, final double[] g) {
		this.correction = correction;
		this.g = g;
		this.gInverse = Affine2D.invert(g);
	}

	/** The split of a correction over a width x height tile. */
	public static AffineFreeCorrection of(final PointMap correction, final int width, final int height) {
		final double[][] d = FieldError.displacementAffine(correction, width, height, FieldError.GRID);
		// displacement d.x = d00 x + d01 y + d02, d.y = d10 x + d11 y + d12; G(x) = x + d(x)
		return new AffineFreeCorrection(correction, new double[] { 1 + d[0][0], d[1][0], d[0][1], 1 + d[1][1],
			d[0][2], d[1][2] });
	}

	/** C'(x) = G^-1(C(x)). */
	@Override
	public void apply(final double x, final double y, final double[] out) {
		correction.apply(x, y, out);
		Affine2D.apply(gInverse, out[0], out[1], out);
	}

	/** G, the affine taken out of the correction ({@link Affine2D} order); a copy. */
	public double[] removed() {
		return g.clone();
	}

	/** The correction as fitted, C = G o C'. */
	public PointMap original() {
		return correction;
	}

	/**
	 * A tile's placement made consistent with C': {@code anchor o G^-1 o relative o G}, where relative is the
	 * tile's fitted placement relative to a reference tile's (corrected pixels of C -> the reference's corrected
	 * pixels) and anchor is where the reference tile lies. The G^-1 on the left is one affine for the whole
	 * montage (the matches cannot see it), chosen so that the reference tile keeps its place and every tile its
	 * pixel size.
	 */
	public double[] placement(final double[] anchor, final double[] relative) {
		final double[] r = relative;
		// a translation stays one exactly (G^-1 o T(t) o G = T(G^-1's linear part t)), without rounding residue
		if (r[0] == 1 && r[1] == 0 && r[2] == 0 && r[3] == 1) {
			final double[] i = gInverse;
			return Affine2D.compose(anchor, new double[] { 1, 0, 0, 1, i[0] * r[4] + i[2] * r[5], i[1] * r[4] + i[3] *
				r[5] });
		}
		return Affine2D.compose(anchor, Affine2D.compose(gInverse, Affine2D.compose(relative, g)));
	}

	/** The area scale of G (its determinant): 1.014 is a 1.4% stretch of the area. */
	public double areaScale() {
		return g[0] * g[3] - g[1] * g[2];
	}

	/** G's rotation in degrees (of its polar part, atan2(b - c, a + d)). */
	public double rotationDegrees() {
		return Math.toDegrees(Math.atan2(g[1] - g[2], g[0] + g[3]));
	}
}
