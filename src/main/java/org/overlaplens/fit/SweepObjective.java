package org.overlaplens.fit;

import java.util.List;
import java.util.Map;

import org.overlaplens.match.PointMatch;

/** The report's objective ({@link PaperObjective}) for matches and given offsets, as the sweep starts from. */
public final class SweepObjective {

	private SweepObjective() {}

	/** Tiles are ordered fixed first, then first seen; the sweep moves index 1 (the second tile). */
	public static PaperObjective of(final List<PointMatch> matches, final Map<String, int[]> tileSizes,
		final Map<String, double[]> offsets, final String fixedTile, final FitOptions options)
	{
		final MatchData d = MatchData.of(matches, tileSizes, offsets, fixedTile);
		return PaperEstimate.objective(d, options, null);
	}
}
