package org.overlaplens.match;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

import org.overlaplens.sift.Feature;

/**
 * The matches of one tile pair: tile indexA (the fixed one) and indexB in the caller's tile list, and the
 * feature pairs in the order {@link WindowMatcher} produced them.
 */
public final class PairMatches {

	public final int indexA, indexB;
	public final List<FeatureMatch> matches;

	public PairMatches(final int indexA, final int indexB, final List<FeatureMatch> matches) {
		this.indexA = indexA;
		this.indexB = indexB;
		this.matches = Collections.unmodifiableList(new ArrayList<>(matches));
	}

	public int size() {
		return matches.size();
	}

	/** As matches.csv rows: raw coordinates in each tile's source frame, tile ids (patch oids). */
	public List<PointMatch> toPointMatches(final String idA, final List<Feature> a, final String idB,
		final List<Feature> b)
	{
		final List<PointMatch> out = new ArrayList<>(matches.size());
		for (final FeatureMatch m : matches) {
			final Feature fa = a.get(m.indexA), fb = b.get(m.indexB);
			out.add(new PointMatch(idA, fa.x, fa.y, idB, fb.x, fb.y));
		}
		return out;
	}

	/** Same, with the tile ids from the geometries. */
	public List<PointMatch> toPointMatches(final List<TileGeometry> tiles, final List<List<Feature>> features) {
		return toPointMatches(tiles.get(indexA).id, features.get(indexA), tiles.get(indexB).id, features.get(
			indexB));
	}
}
