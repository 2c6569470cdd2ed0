package org.overlaplens.analysis;

import java.util.ArrayList;
import java.util.List;

import org.overlaplens.match.Overlap;
import org.overlaplens.match.PairMatches;
import org.overlaplens.match.PointMatch;
import org.overlaplens.match.Rect;
import org.overlaplens.match.TileGeometry;
import org.overlaplens.sift.Feature;

/**
 * The report's Delta_x, Delta_y (section 3.1) for one tile pair, restricted to a region (the 4-way
 * overlap). Both points of a match are mapped through their tile's affine (the offsets) to world and from
 * there into the frame tile's pixels (the region's frame: the first tile of the 4-way region, T0); then
 * <pre>
 *   dx = x(fixed tile's point) - x(other tile's point),  dy likewise,
 * </pre>
 * so dx &gt; 0 means the fixed tile sees the point further right than the offsets predict from the other
 * tile. x, y are the fixed tile's point relative to the region's top-left corner. A match is kept when
 * that point lies inside the region.
 */
public final class PairDifferences {

	/** e.g. "T0T1": the tiles' indices in the caller's list, fixed tile first. */
	public final String pair;
	public final double[] x, y, dx, dy;

	public PairDifferences(final String pair, final double[] x, final double[] y, final double[] dx,
		final double[] dy)
	{
		if (y.length != x.length || dx.length != x.length || dy.length != x.length)
			throw new IllegalArgumentException("arrays of different lengths");
		this.pair = pair;
		this.x = x;
		this.y = y;
		this.dx = dx;
		this.dy = dy;
	}

	public int size() {
		return x.length;
	}

	/**
	 * @param a the fixed tile (tileA of the matches), b the other
	 * @param frame the tile whose pixel frame the region is given in
	 * @param region the region in frame's pixels
	 */
	public static PairDifferences of(final String pair, final List<PointMatch> matches, final TileGeometry a,
		final TileGeometry b, final TileGeometry frame, final Rect region)
	{
		final List<double[]> rows = new ArrayList<>();
		final double[] w = new double[2], pa = new double[2], pb = new double[2];
		for (final PointMatch m : matches) {
			a.toWorld(m.xa, m.ya, w);
			frame.toLocal(w[0], w[1], pa);
			if (!region.contains(pa[0], pa[1])) continue;
			b.toWorld(m.xb, m.yb, w);
			frame.toLocal(w[0], w[1], pb);
			rows.add(new double[] { pa[0] - region.x0, pa[1] - region.y0, pa[0] - pb[0], pa[1] - pb[1] });
		}
		final int n = rows.size();
		final double[] x = new double[n], y = new double[n], dx = new double[n], dy = new double[n];
		for (int i = 0; i < n; i++) {
			final double[] r = rows.get(i);
			x[i] = r[0];
			y[i] = r[1];
			dx[i] = r[2];
			dy[i] = r[3];
		}
		return new PairDifferences(pair, x, y, dx, dy);
	}

	/**
	 * All pairs of the region's tiles that have matches, named "T{i}T{j}" by tile index, in the order of
	 * {@code pairs}; the frame is the region's first tile.
	 */
	public static List<PairDifferences> inRegion(final Overlap region, final List<TileGeometry> tiles,
		final List<List<Feature>> features, final List<PairMatches> pairs)
	{
		final List<PairDifferences> out = new ArrayList<>();
		final TileGeometry frame = region.tile(0);
		for (final PairMatches pm : pairs) {
			if (!region.involves(pm.indexA) || !region.involves(pm.indexB)) continue;
			out.add(of("T" + pm.indexA + "T" + pm.indexB, pm.toPointMatches(tiles, features), tiles.get(pm.indexA),
				tiles.get(pm.indexB), frame, region.rect(0)));
		}
		return out;
	}
}
