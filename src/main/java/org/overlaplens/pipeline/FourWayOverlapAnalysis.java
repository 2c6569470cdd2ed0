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
import org.overlaplens.util.NumberText;

/**
 * The method's analyses (section 3) on one 4-way overlap: on a 2x2 montage its only one; on a larger grid
 * the one whose centre is nearest the montage's centre ({@link #centralBlock}), where the lens is seen by
 * four tiles in their corners as in the method's Table 1. Matched with the wider analysis window (w = 59), cut
 * into 4 x 4 patches for Figure 1 and into 4 row and 4 column bands for Table 2. Null fields when no four tiles
 * share a 4-way overlap (then there is nothing to compare); {@link #note} says which block it was, or why none.
 */
final class FourWayOverlapAnalysis {

	/** Smallest 4-way region (px per side) worth cutting into Figure 1's 4 x 4 patches. */
	static final double MIN_REGION = 8;

	/** The 4 tiles (indices into the chosen tiles, ascending) of the analysed block; null if none. */
	int[] block;
	/** The 4-way region (null if none), its per-pair differences, Figure 1's patches and Table 2's bands. */
	Overlap region;
	List<PairDifferences> differences;
	List<PatchStatistics.Patch> patches;
	List<BandRegression.Band> bands;
	/** Which block was analysed and why that one, or why none was. */
	String note;

	/**
	 * The four tiles whose shared region (at least {@link #MIN_REGION} px per side) lies nearest the centre of
	 * the montage's bounding box, ties to the lowest indices; null when no four tiles share one. A tie is any
	 * distance within {@link #TIE} of the smallest tile side: a regular grid has several central blocks the
	 * same distance away, and a pixel of offset correction must not change which one (--list-tiles names the
	 * block from the project's positions, the run from the corrected ones). Candidates are
	 * the 4-cliques of the overlapping pairs (any shared area), so a grid costs a few per tile, not n^4.
	 */
	/** Distances closer than this fraction of the smallest tile side are a tie. */
	static final double TIE = 0.02;

	static int[] centralBlock(final List<TileGeometry> placed) {
		final int n = placed.size();
		if (n < 4) return null;
		final boolean[][] near = new boolean[n][n];
		for (final Overlap ov : OverlapFinder.pairs(placed)) {
			near[ov.index(0)][ov.index(1)] = true;
			near[ov.index(1)][ov.index(0)] = true;
		}
		double x0 = Double.POSITIVE_INFINITY, y0 = x0, x1 = Double.NEGATIVE_INFINITY, y1 = x1;
		for (final TileGeometry t : placed) for (final double[] c : t.worldCorners()) {
			x0 = Math.min(x0, c[0]);
			y0 = Math.min(y0, c[1]);
			x1 = Math.max(x1, c[0]);
			y1 = Math.max(y1, c[1]);
		}
		final double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
		double side = Double.POSITIVE_INFINITY;
		for (final TileGeometry t : placed) side = Math.min(side, Math.min(t.width, t.height));
		final double tie = TIE * side;
		int[] best = null;
		double bestD = Double.POSITIVE_INFINITY;
		for (int a = 0; a < n; a++) for (int b = a + 1; b < n; b++) {
			if (!near[a][b]) continue;
			for (int c = b + 1; c < n; c++) {
				if (!near[a][c] || !near[b][c]) continue;
				for (int d = c + 1; d < n; d++) {
					if (!near[a][d] || !near[b][d] || !near[c][d]) continue;
					final Overlap r = OverlapFinder.shared(placed, a, b, c, d);
					if (!large(r)) continue;
					final double[] m = middle(r.worldPolygon());
					final double dist = Math.hypot(m[0] - cx, m[1] - cy);
					// nearer by more than a tie only: the first (lowest indices) wins a tie
					if (best == null || dist < bestD - tie) {
						bestD = dist;
						best = new int[] { a, b, c, d };
					}
				}
			}
		}
		return best;
	}

	private static boolean large(final Overlap r) {
		return r != null && r.rect(0).width() >= MIN_REGION && r.rect(0).height() >= MIN_REGION;
	}

	/** Mean of a polygon's vertices (the region is a near-rectangle: its middle). */
	private static double[] middle(final double[][] poly) {
		double x = 0, y = 0;
		for (final double[] p : poly) {
			x += p[0];
			y += p[1];
		}
		return new double[] { x / poly.length, y / poly.length };
	}

	/**
	 * @param block the four tiles to analyse ({@link #centralBlock}), null when none share a 4-way overlap
	 * @param features per tile, the features of the block's tiles (the others may be null)
	 * @param names per tile, its name in messages ({@link TileName})
	 */
	static FourWayOverlapAnalysis run(final int[] block, final List<TileGeometry> placed, final List<String> names,
		final List<List<Feature>> features, final List<FeatureIndex> indices, final List<Overlap> overlaps,
		final EstimateOptions o, final Progress progress)
	{
		final FourWayOverlapAnalysis a = new FourWayOverlapAnalysis();
		if (placed.size() < 4) {
			a.note = "Figure 1 and Table 2 need four tiles sharing a 4-way overlap; this run has " + placed.size() + ".";
			progress.stage("analyses", a.note);
			return a;
		}
		if (block == null) {
			a.note = "no four of the " + placed.size() + " tiles share a 4-way overlap (a 2x2 block sharing a corner), " +
				"so Figure 1 and Table 2 are not computed.";
			progress.stage("analyses", a.note);
			return a;
		}
		a.block = block.clone();
		a.region = OverlapFinder.shared(placed, block);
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
		final List<String> ids = new ArrayList<>();
		for (final int i : block) ids.add(names.get(i));
		a.note = String.format(Locale.ROOT, "the 4-way overlap of %s (%.0f x %.0f px)%s", String.join(", ", ids),
			w, h, placed.size() == 4 ? "" : ", the one nearest the montage centre");
		progress.stage("analyses", String.format(Locale.ROOT, "%s: %d matches within %s px over %d pairs -> " +
			"patch_stats.csv, band_regression.csv", a.note, n, NumberText.asTyped(o.analysisWindow), a.differences
				.size()));
		return a;
	}
}
