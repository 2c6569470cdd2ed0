package org.overlaplens.pipeline;

import java.util.ArrayList;
import java.util.List;

import org.overlaplens.match.FeatureIndex;
import org.overlaplens.match.PairMatches;
import org.overlaplens.match.PointMatch;
import org.overlaplens.match.Rect;
import org.overlaplens.match.TileGeometry;
import org.overlaplens.match.TranslationEstimate;
import org.overlaplens.match.TranslationEstimator;
import org.overlaplens.match.WindowMatcher;
import org.overlaplens.sift.Feature;
import org.overlaplens.sift.SiftParameters;
import org.overlaplens.trakem2.TrakEM2Patch;

/**
 * The default {@link MatchingBackend}: everything in this process, tile after tile with all threads on each
 * tile, a progress line as each tile is done (SIFT is the long stage).
 */
final class LocalMatching implements MatchingBackend {

	private final StageTimer timer;
	private final Progress progress;
	private int threads = 1;

	LocalMatching(final StageTimer timer, final Progress progress) {
		this.timer = timer;
		this.progress = progress;
	}

	@Override
	public Layer extract(final List<TrakEM2Patch> patches, final List<List<Rect>> regions, final SiftParameters sift,
		final int threadsPerTile)
	{
		threads = threadsPerTile;
		final List<List<Feature>> features = new ArrayList<>();
		final List<FeatureIndex> indices = new ArrayList<>();
		for (int i = 0; i < patches.size(); i++) {
			final TrakEM2Patch p = patches.get(i);
			timer.start("features " + p.oid);
			final List<Feature> f = TileFeatures.extract(p, regions.get(i), sift, threadsPerTile);
			features.add(f);
			indices.add(new FeatureIndex(f));
			timer.stop();
			progress.step("features", i + 1, patches.size(), EstimatePipeline.featureLine(p, f.size()));
		}
		return new InProcess(features, indices);
	}

	private final class InProcess implements Layer {

		final List<List<Feature>> features;
		final List<FeatureIndex> indices;

		InProcess(final List<List<Feature>> features, final List<FeatureIndex> indices) {
			this.features = features;
			this.indices = indices;
		}

		@Override
		public int[] featureCounts() {
			final int[] n = new int[features.size()];
			for (int i = 0; i < n.length; i++) n[i] = features.get(i).size();
			return n;
		}

		@Override
		public List<TranslationEstimate> translations(final int[] pa, final int[] pb, final List<TileGeometry> tiles,
			final double tolerance, final double norm)
		{
			final TranslationEstimator te = new TranslationEstimator().tolerance(tolerance).norm(norm);
			final List<TranslationEstimate> out = new ArrayList<>();
			for (int k = 0; k < pa.length; k++)
				out.add(te.estimate(indices.get(pa[k]), tiles.get(pa[k]), indices.get(pb[k]), tiles.get(pb[k])));
			return out;
		}

		@Override
		public List<List<PointMatch>> matches(final int[] pa, final int[] pb, final List<TileGeometry> placed,
			final double window, final double norm)
		{
			final WindowMatcher matcher = new WindowMatcher().window(window).norm(norm).threads(threads);
			final List<List<PointMatch>> out = new ArrayList<>();
			for (int k = 0; k < pa.length; k++) {
				final int a = pa[k], b = pb[k];
				final PairMatches pm = new PairMatches(a, b, matcher.match(indices.get(a), placed.get(a), indices.get(b),
					placed.get(b)));
				out.add(pm.toPointMatches(placed, features));
			}
			return out;
		}

		@Override
		public List<List<Feature>> features(final int[] tiles) {
			final List<List<Feature>> out = new ArrayList<>();
			for (int i = 0; i < features.size(); i++) out.add(null);
			for (final int t : tiles) out.set(t, features.get(t));
			return out;
		}

		@Override
		public void close() {
			// garbage collected with the layer
		}
	}
}
