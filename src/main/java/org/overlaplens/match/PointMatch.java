package org.overlaplens.match;

/**
 * One pairwise correspondence: the same specimen point seen at (xa, ya) in tile A and (xb, yb) in
 * tile B, in raw (distorted) pixels of each tile's own source image. Tile ids are the patches' oids
 * (or any string id for correspondences measured by other tools).
 */
public final class PointMatch {

	public final String tileA, tileB;
	public final double xa, ya, xb, yb;

	public PointMatch(final String tileA, final double xa, final double ya, final String tileB, final double xb,
		final double yb)
	{
		this.tileA = tileA;
		this.xa = xa;
		this.ya = ya;
		this.tileB = tileB;
		this.xb = xb;
		this.yb = yb;
	}

	@Override
	public String toString() {
		return tileA + "(" + xa + "," + ya + ") ~ " + tileB + "(" + xb + "," + yb + ")";
	}
}
