package org.overlaplens.fit;

import java.util.List;
import java.util.Map;

import org.overlaplens.match.PointMatch;

/**
 * The report's mean-distance objective ({@link MeanDistanceObjective}) for matches and given offsets, as the
 * sweep starts from.
 */
public final class SweepObjective {

	private SweepObjective() {}

	/** Tiles are ordered fixed first, then first seen; the sweep moves index 1 (the second tile). */
	public static MeanDistanceObjective of(final List<PointMatch> matches, final Map<String, int[]> tileSizes,
		final Map<String, double[]> offsets, final String fixedTile, final FitOptions options)
	{
		final IndexedMatches d = IndexedMatches.of(matches, tileSizes, offsets, fixedTile);
		return MeanDistanceEstimator.objective(d, options, null);
	}

	/**
	 * Index of a tile in the objective's offset arrays (the fixed tile is 0, then tiles in order of
	 * first appearance in the matches), for {@link OffsetSweep#run}; -1 when the tile has no matches.
	 */
	public static int tileIndex(final List<PointMatch> matches, final String fixedTile, final String tile) {
		final java.util.List<String> order = new java.util.ArrayList<>();
		order.add(fixedTile);
		for (final PointMatch m : matches) {
			if (!order.contains(m.tileA)) order.add(m.tileA);
			if (!order.contains(m.tileB)) order.add(m.tileB);
		}
		return order.indexOf(tile);
	}
}
