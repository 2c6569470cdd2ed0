package org.overlaplens.pipeline;

import java.util.Collections;
import java.util.List;
import java.util.Map;

import org.overlaplens.match.Rect;
import org.overlaplens.match.TileGeometry;
import org.overlaplens.match.TranslationEstimate;
import org.overlaplens.match.PointMatch;
import org.overlaplens.sift.Feature;
import org.overlaplens.sift.SiftParameters;
import org.overlaplens.trakem2.TrakEM2Patch;

/**
 * Where the heavy part of {@code estimate} runs: SIFT per tile (only in its overlaps), the translation
 * pre-estimate and the window matching per pair. {@link EstimatePipeline} keeps everything else (the offset
 * solve, the analyses, the fit, the outputs), so every backend gives the same answer as the in-process one
 * as long as it calls the same per-tile and per-pair code ({@link TileFeatures#extract},
 * {@code TranslationEstimator.estimate}, {@code WindowMatcher.match}). The Spark job in spark/ is the other
 * implementation. Results must not depend on how the work is split.
 */
public interface MatchingBackend {

	/**
	 * Starts one layer: the features of tile i in its regions {@code regions.get(i)} (image pixels).
	 *
	 * @param threads threads an in-process backend may use per tile
	 */
	Layer extract(List<TrakEM2Patch> patches, List<List<Rect>> regions, SiftParameters sift, int threads);

	/** What run.json records about where the work ran (a cluster's executors and cores); empty by default. */
	default Map<String, Object> runInfo() {
		return Collections.emptyMap();
	}

	/**
	 * Ends the work still running at the backend for every layer (a cluster's jobs), when one layer of estimate
	 * --all-layers failed and the others are of no use: they end soon, rather than each printing its own failure
	 * later. Nothing by default.
	 */
	default void cancelAll() {}

	/** One layer's features, held wherever the backend keeps them, and the per-pair work on them. */
	interface Layer extends AutoCloseable {

		/** Features found per tile, in tile order. */
		int[] featureCounts();

		/**
		 * The SHA-256 (hex, as {@link Checksums#sha256}) of each tile's image, in tile order, where the backend
		 * read the images anyway; null (the default) has the driver hash them.
		 */
		default String[] imageChecksums() {
			return null;
		}

		/**
		 * The translation pre-estimate of each pair (pa[k], pb[k]) of tile indices, with
		 * {@code new TranslationEstimator().tolerance(tolerance).norm(norm)} on the tiles' geometries.
		 */
		List<TranslationEstimate> translations(int[] pa, int[] pb, List<TileGeometry> tiles, double tolerance,
			double norm);

		/**
		 * The report's window matches of each pair (A = pa[k] fixed), with
		 * {@code new WindowMatcher().window(window).norm(norm)} on the placed geometries, as matches.csv rows.
		 */
		List<List<PointMatch>> matches(int[] pa, int[] pb, List<TileGeometry> placed, double window, double norm);

		/** The features of the listed tiles, in tile order over all tiles; null for the tiles not listed. */
		List<List<Feature>> features(int[] tiles);

		/** Frees what the backend holds for this layer. */
		@Override
		void close();
	}
}
