package org.overlaplens.pipeline;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import org.overlaplens.analysis.BandRegression;
import org.overlaplens.analysis.PairDifferences;
import org.overlaplens.analysis.PatchStatistics;
import org.overlaplens.match.FeatureIndex;
import org.overlaplens.match.Overlap;
import org.overlaplens.match.OverlapFinder;
import org.overlaplens.match.PairMatches;
import org.overlaplens.match.TileGeometry;
import org.overlaplens.match.WindowMatcher;
import org.overlaplens.sift.Feature;

/**
 * The report's analyses (section 3): the 4-way overlap of the first four tiles, matched with the wider
 * analysis window (w = 59), cut into 4 x 4 patches for Figure 1 and into 4 row and 4 column bands for
 * Table 2. Null fields when the tiles share no 4-way overlap (then there is nothing to compare).
 */
final class FourWayOverlapAnalysis {

	/** The 4-way region (null if none), its per-pair differences, Figure 1's patches and Table 2's bands. */
	Overlap region;
	List<PairDifferences> differences;
	List<PatchStatistics.Patch> patches;
	List<BandRegression.Band> bands;
	String note;

	static FourWayOverlapAnalysis run(final List<TileGeometry> placed, final List<List<Feature>> features,
		final List<FeatureIndex> indices, final List<Overlap> overlaps, final EstimateOptions o, final Progress progress)
	{
		final FourWayOverlapAnalysis a = new FourWayOverlapAnalysis();
		if (placed.size() < 4) {
			a.note = "Figure 1 and Table 2 need four tiles sharing a 4-way overlap; this run has " + placed.size() + ".";
			progress.stage("analyses", a.note);
			return a;
		}
		a.region = OverlapFinder.shared(placed, 0, 1, 2, 3);
		if (a.region == null || a.region.rect(0).width() < 8 || a.region.rect(0).height() < 8) {
			a.region = null;
			a.note = "the first four tiles share no 4-way overlap; list a 2x2 block first with --tiles for Figure 1 " +
				"and Table 2.";
			progress.stage("analyses", a.note);
			return a;
		}
		final List<Overlap> inRegion = new ArrayList<>();
		for (final Overlap ov : overlaps)
			if (a.region.involves(ov.index(0)) && a.region.involves(ov.index(1))) inRegion.add(ov);
		final List<PairMatches> pairs = new WindowMatcher().window(o.analysisWindow).norm(o.norm).threads(o.threads)
			.matchPairs(inRegion, placed, indices);
		a.differences = PairDifferences.inRegion(a.region, placed, features, pairs);
		final double w = a.region.rect(0).width(), h = a.region.rect(0).height();
		a.patches = PatchStatistics.compute(a.differences, w, h, PatchStatistics.DEFAULT_DIVISIONS);
		a.bands = BandRegression.compute(a.differences, w, h, BandRegression.DEFAULT_BANDS);
		int n = 0;
		for (final PairDifferences d : a.differences) n += d.size();
		progress.stage("analyses", String.format(Locale.ROOT, "4-way overlap %.0f x %.0f px: %d matches within %s px " +
			"over %d pairs -> patch_stats.csv, band_regression.csv", w, h, n, EstimateReport.fmt(o.analysisWindow), a
				.differences.size()));
		return a;
	}
}
