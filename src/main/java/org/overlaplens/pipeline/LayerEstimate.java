package org.overlaplens.pipeline;

import java.util.ArrayList;
import java.util.List;

import org.overlaplens.fit.LensFit;
import org.overlaplens.fit.OffsetSweep;
import org.overlaplens.match.Overlap;
import org.overlaplens.match.PointMatch;
import org.overlaplens.match.TranslationEstimate;
import org.overlaplens.trakem2.TrakEM2Patch;

/**
 * What estimate found on one layer's tiles, everything its outputs are written from: the features per tile,
 * the offset pre-estimate per pair, the window matches, the report's analyses, the fit and the sweep.
 */
final class LayerEstimate {

	/** The chosen patches (the first is fixed) and their overlaps, with pair k's tiles overlaps.get(k).index(0, 1). */
	final List<TrakEM2Patch> patches;
	final List<Overlap> overlaps;
	/** Features found per tile, in its overlaps. */
	int[] featureCounts;
	/** The images' SHA-256 as the backend computed them where it read them, or null (hashed here). */
	String[] imageChecksums;
	/** Pair k's translation pre-estimate and each tile's offset correction (world px). */
	List<TranslationEstimate> estimates;
	double[][] shift;
	/** The tiles as placed after the offset correction: the fit starts from these. */
	TileSet placed;
	/** Pair k's window matches, and all of them in pair order (matches.csv). */
	List<List<PointMatch>> pairs;
	final List<PointMatch> matches = new ArrayList<>();
	FourWayOverlapAnalysis analysis;
	LensFit fit;
	/** The offset sweep, or null when not asked for. */
	Sweep sweep;
	/** Warnings about the layer (offsets, tiles the fit left out) and about the tiles' affines, for result.json. */
	final List<String> layerWarnings = new ArrayList<>();
	final List<String> placementWarnings = new ArrayList<>();

	LayerEstimate(final List<TrakEM2Patch> patches, final List<Overlap> overlaps) {
		this.patches = patches;
		this.overlaps = overlaps;
	}

	/** The report's offset sweep of the second tile (Figures 2-5): its grid and one row per cell. */
	static final class Sweep {
		final String movedTile;
		final double[] dxs, dys;
		final List<OffsetSweep.Row> rows;

		Sweep(final String movedTile, final double[] dxs, final double[] dys, final List<OffsetSweep.Row> rows) {
			this.movedTile = movedTile;
			this.dxs = dxs;
			this.dys = dys;
			this.rows = rows;
		}
	}
}
