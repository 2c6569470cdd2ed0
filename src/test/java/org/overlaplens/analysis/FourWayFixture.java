package org.overlaplens.analysis;

import java.util.ArrayList;
import java.util.List;

import org.overlaplens.match.FeatureIndex;
import org.overlaplens.match.Overlap;
import org.overlaplens.match.OverlapFinder;
import org.overlaplens.match.PairMatches;
import org.overlaplens.match.Rect;
import org.overlaplens.match.SyntheticMontage;
import org.overlaplens.match.TileGeometry;
import org.overlaplens.match.WindowMatcher;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.sift.Feature;

/**
 * Shared test data of the analyses: the report's 2x2 block at 2048 px with a known division model
 * (K = 2e-11 (12288/2048)^2, centre off the middle), points sampled around the 4-way region, matched with
 * the report's w = 59 and t = 200 at the true offsets; plus the noise-free prediction of dx, dy.
 */
final class FourWayFixture {

	final SyntheticMontage montage;
	final Overlap region;
	final List<PairDifferences> differences;

	FourWayFixture(final long seed) {
		final int tile = 2048;
		final double k = 2e-11 * 36;
		final List<TileGeometry> geo = new SyntheticMontage(tile, k, 0, 0, 0, 0, 0, 0, 0, 0, 0).tiles;
		final Overlap r = OverlapFinder.shared(geo, 0, 1, 2, 3);
		final double[][] poly = r.worldPolygon();
		final double m = 70;
		montage = new SyntheticMontage(tile, k, 0.42 * tile, 0.55 * tile, 0.03, 0.1, 0.2, 0, 0, 0, seed, new double[] {
			poly[0][0] - m, poly[0][1] - m, poly[2][0] + m, poly[2][1] + m });
		region = OverlapFinder.shared(montage.tiles, 0, 1, 2, 3);
		final List<FeatureIndex> idx = new ArrayList<>();
		for (final List<Feature> f : montage.features) idx.add(new FeatureIndex(f));
		final List<PairMatches> pairs = new WindowMatcher().window(59).matchPairs(OverlapFinder.pairs(montage.tiles),
			montage.tiles, idx);
		differences = PairDifferences.inRegion(region, montage.tiles, montage.features, pairs);
	}

	double width() {
		return region.rect(0).width();
	}

	double height() {
		return region.rect(0).height();
	}

	/**
	 * Noise-free {dx, dy} of pair (a, b) for a point the fixed tile a sees at region position (x, y): the
	 * specimen point there is P = o_a + model(seen - o_a) (eq. 1-2), tile b sees it at inverse(P - o_b).
	 */
	double[] predicted(final int a, final int b, final double x, final double y) {
		final RadialDivisionModel model = montage.model;
		final Rect rr = region.rect(0);
		final TileGeometry frame = montage.tiles.get(0), ta = montage.tiles.get(a), tb = montage.tiles.get(b);
		final double[] w = new double[2], u = new double[2], d = new double[2];
		frame.toWorld(rr.x0 + x, rr.y0 + y, w);
		model.apply(w[0] - ta.offsetX(), w[1] - ta.offsetY(), u);
		final double px = u[0] + ta.offsetX(), py = u[1] + ta.offsetY();
		model.inverse(px - tb.offsetX(), py - tb.offsetY(), d);
		return new double[] { w[0] - (d[0] + tb.offsetX()), w[1] - (d[1] + tb.offsetY()) };
	}

	static int[] tilesOf(final String pair) {
		return new int[] { pair.charAt(1) - '0', pair.charAt(3) - '0' };
	}
}
