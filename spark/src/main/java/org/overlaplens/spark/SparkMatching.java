package org.overlaplens.spark;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.apache.spark.TaskContext;
import org.apache.spark.api.java.JavaPairRDD;
import org.apache.spark.api.java.JavaSparkContext;
import org.apache.spark.broadcast.Broadcast;
import org.apache.spark.storage.StorageLevel;
import org.overlaplens.OverlapLensException;
import org.overlaplens.match.FeatureIndex;
import org.overlaplens.match.PairMatches;
import org.overlaplens.match.PointMatch;
import org.overlaplens.match.Rect;
import org.overlaplens.match.TileGeometry;
import org.overlaplens.match.TranslationEstimate;
import org.overlaplens.match.TranslationEstimator;
import org.overlaplens.match.WindowMatcher;
import org.overlaplens.pipeline.MatchingBackend;
import org.overlaplens.sift.Feature;
import org.overlaplens.sift.SiftParameters;
import org.overlaplens.trakem2.TrakEM2Patch;

import scala.Tuple2;

/**
 * {@link MatchingBackend} on Spark: one task per tile reads its image on an executor and runs SIFT in its
 * overlaps; the features stay on the executors (cached). Each pair's two feature sets are joined by pair
 * on an executor for the translation pre-estimate and, once the driver has solved the offsets, for the
 * window matching. Only estimates, matches, feature counts and the images' checksums (hashed by the executor
 * that read the image) come back to the driver (and the features of the 2x2 block whose 4-way overlap the
 * method's analyses use, the one nearest the montage centre).
 */
public final class SparkMatching implements MatchingBackend {

	private final JavaSparkContext sc;

	public SparkMatching(final JavaSparkContext sc) {
		this.sc = sc;
	}

	@Override
	public Map<String, Object> runInfo() {
		return SparkCluster.describe(sc);
	}

	/** A failed layer of --all-layers ends the other layers' jobs, so they end before the context stops. */
	@Override
	public void cancelAll() {
		sc.cancelAllJobs();
	}

	@Override
	public Layer extract(final List<TrakEM2Patch> patches, final List<List<Rect>> regions, final SiftParameters sift,
		final int threads)
	{
		final List<TileTask> tasks = new ArrayList<>();
		for (int i = 0; i < patches.size(); i++) tasks.add(new TileTask(i, patches.get(i), regions.get(i)));
		// the driver's settings travel to the executors in the closure (SiftParameters is Serializable)
		final SiftParameters settings = sift.copy();
		final JavaPairRDD<Integer, FeatureBlock> features = sc.parallelize(tasks, Math.max(1, tasks.size()))
			.mapToPair(t -> new Tuple2<>(t.tile, t.extract(settings, cpusOfThisTask())))
			.persist(StorageLevel.MEMORY_AND_DISK_SER());
		return new OnSpark(features, patches.size());
	}

	/** SIFT uses the cores Spark gave the task (spark.task.cpus); the features do not depend on it. */
	static int cpusOfThisTask() {
		final TaskContext c = TaskContext.get();
		return c == null ? 1 : Math.max(1, c.cpus());
	}

	/**
	 * A Spark action; a failed job (Spark wraps what the executor threw) becomes the executor's
	 * OverlapLensException, of its kind (a bad image names its file and the executor's host; an image no executor sees, the
	 * message {@link ImageSeenNowhere} ended the job with), else one line saying the job
	 * failed, with the executors lost and where their logs are.
	 */
	<T> T action(final java.util.function.Supplier<T> job) {
		try {
			return job.get();
		}
		catch (final Exception e) {
			for (Throwable t = e; t != null; t = t.getCause())
				if (t instanceof OverlapLensException) throw new OverlapLensException(((OverlapLensException) t).kind(), t
					.getMessage(), e);
			// a job the driver ended itself: an image no executor can see (Spark's cause is only "cancelled")
			final String nowhere = ImageSeenNowhere.endedWith(sc.sc());
			if (nowhere != null) throw new OverlapLensException(nowhere, e);
			// Spark's own abort (a task excluded on every executor) quotes the executor's error in its text only
			final String quoted = quoted(e.getMessage());
			if (quoted != null) throw new OverlapLensException(quoted, e);
			final String m = e.getMessage() == null ? e.toString() : e.getMessage().split("\n")[0];
			throw new OverlapLensException(SparkCluster.explain("the Spark job failed: " + m, sc), e);
		}
	}

	/** The message of an OverlapLensException that Spark's text of a failed job quotes, or null. */
	static String quoted(final String sparkMessage) {
		if (sparkMessage == null) return null;
		final String name = OverlapLensException.class.getName() + ": ";
		final int at = sparkMessage.indexOf(name);
		if (at < 0) return null;
		final int end = sparkMessage.indexOf('\n', at);
		return sparkMessage.substring(at + name.length(), end < 0 ? sparkMessage.length() : end).trim();
	}

	private final class OnSpark implements Layer {

		final JavaPairRDD<Integer, FeatureBlock> features;
		final int n;
		int[] counts;
		String[] checksums;

		OnSpark(final JavaPairRDD<Integer, FeatureBlock> features, final int n) {
			this.features = features;
			this.n = n;
		}

		@Override
		public int[] featureCounts() {
			if (counts == null) {
				counts = new int[n];
				checksums = new String[n];
				for (final Map.Entry<Integer, Tuple2<Integer, String>> e : action(() -> features.mapValues(f -> new Tuple2<>(f
					.size(), f.imageSha256)).collectAsMap()).entrySet()) {
					counts[e.getKey()] = e.getValue()._1;
					checksums[e.getKey()] = e.getValue()._2;
				}
			}
			return counts.clone();
		}

		@Override
		public String[] imageChecksums() {
			featureCounts();
			return checksums.clone();
		}

		/**
		 * Both feature sets of every pair k (pa[k], pb[k]), side by side on an executor: (k, [a, b]), for one
		 * action: the broadcast it needs is destroyed once {@code job} has run (after a failed one, unpersisted only).
		 */
		private <T> T byPair(final int[] pa, final int[] pb, final java.util.function.Function<JavaPairRDD<Integer,
			FeatureBlock[]>, T> job)
		{
			final int[][] pairsOf = new int[n][];
			final int[] fill = new int[n];
			for (int k = 0; k < pa.length; k++) {
				fill[pa[k]]++;
				fill[pb[k]]++;
			}
			for (int i = 0; i < n; i++) pairsOf[i] = new int[fill[i]];
			Arrays.fill(fill, 0);
			for (int k = 0; k < pa.length; k++) {
				pairsOf[pa[k]][fill[pa[k]]++] = k;
				pairsOf[pb[k]][fill[pb[k]]++] = k;
			}
			final Broadcast<int[][]> pairs = sc.broadcast(pairsOf);
			final int[] a = pa.clone();
			final int partitions = Math.max(1, Math.min(pa.length, sc.defaultParallelism() * 4));
			final T result;
			try {
				result = action(() -> job.apply(features.flatMapToPair(t -> {
					final List<Tuple2<Integer, FeatureBlock>> out = new ArrayList<>();
					for (final int k : pairs.value()[t._1]) out.add(new Tuple2<>(k, t._2));
					return out.iterator();
				}).groupByKey(partitions).mapToPair(g -> {
					final FeatureBlock[] ab = new FeatureBlock[2];
					for (final FeatureBlock f : g._2) ab[f.tile == a[g._1] ? 0 : 1] = f;
					return new Tuple2<>(g._1, ab);
				})));
			}
			catch (final RuntimeException | Error e) {
				// a failed job's stages may still be submitted by Spark's scheduler after the action has thrown:
				// destroying the broadcast now made it log a trace ("used after it was destroyed"); drop only the
				// executors' copies and leave the rest to Spark's cleaner
				pairs.unpersist(false);
				throw e;
			}
			pairs.destroy();
			return result;
		}

		@Override
		public List<TranslationEstimate> translations(final int[] pa, final int[] pb, final List<TileGeometry> tiles,
			final double tolerance, final double norm)
		{
			final ArrayList<TileSpec> specs = TileSpec.of(tiles);
			final int[] a = pa.clone(), b = pb.clone();
			final Map<Integer, double[]> est = byPair(pa, pb, rdd -> rdd.mapToPair(p -> {
				final int k = p._1;
				final TranslationEstimate e = new TranslationEstimator().tolerance(tolerance).norm(norm).estimate(
					new FeatureIndex(p._2[0].features()), specs.get(a[k]).geometry(), new FeatureIndex(p._2[1].features()),
					specs.get(b[k]).geometry());
				return new Tuple2<>(k, pack(e));
			}).collectAsMap());
			final List<TranslationEstimate> out = new ArrayList<>();
			for (int k = 0; k < pa.length; k++) {
				out.add(unpack(est.get(k)));
			}
			return out;
		}

		@Override
		public List<List<PointMatch>> matches(final int[] pa, final int[] pb, final List<TileGeometry> placed,
			final double window, final double norm)
		{
			final ArrayList<TileSpec> specs = TileSpec.of(placed);
			final int[] a = pa.clone(), b = pb.clone();
			final Map<Integer, double[]> got = byPair(pa, pb, rdd -> rdd.mapToPair(p -> {
				final int k = p._1;
				final List<Feature> fa = p._2[0].features(), fb = p._2[1].features();
				final PairMatches pm = new PairMatches(a[k], b[k], new WindowMatcher().window(window).norm(norm).threads(
					cpusOfThisTask()).match(new FeatureIndex(fa), specs.get(a[k]).geometry(), new FeatureIndex(fb), specs
						.get(b[k]).geometry()));
				final List<PointMatch> m = pm.toPointMatches("a", fa, "b", fb);
				final double[] xy = new double[4 * m.size()];
				for (int i = 0; i < m.size(); i++) {
					final PointMatch q = m.get(i);
					xy[4 * i] = q.xa;
					xy[4 * i + 1] = q.ya;
					xy[4 * i + 2] = q.xb;
					xy[4 * i + 3] = q.yb;
				}
				return new Tuple2<>(k, xy);
			}).collectAsMap());
			final List<List<PointMatch>> out = new ArrayList<>();
			for (int k = 0; k < pa.length; k++) {
				final double[] xy = got.get(k);
				final String ida = placed.get(pa[k]).id, idb = placed.get(pb[k]).id;
				final List<PointMatch> m = new ArrayList<>(xy.length / 4);
				for (int i = 0; i < xy.length; i += 4) m.add(new PointMatch(ida, xy[i], xy[i + 1], idb, xy[i + 2], xy[i + 3]));
				out.add(m);
			}
			return out;
		}

		@Override
		public List<List<Feature>> features(final int[] tiles) {
			final Set<Integer> wanted = new HashSet<>();
			for (final int t : tiles) wanted.add(t);
			final List<List<Feature>> out = new ArrayList<>();
			for (int i = 0; i < n; i++) out.add(null);
			if (wanted.isEmpty()) return out;
			for (final Tuple2<Integer, FeatureBlock> t : action(() -> features.filter(t -> wanted.contains(t._1))
				.collect()))
				out.set(t._1, t._2.features());
			return out;
		}

		@Override
		public void close() {
			features.unpersist(true);
		}
	}

	/**
	 * A pair's translation estimate as the executor returns it: the five figures, then its comparable peaks as
	 * {dx, dy, support} triples (the offsets' loop check and their warnings read them, as on one machine).
	 */
	static double[] pack(final TranslationEstimate e) {
		final double[] packed = new double[5 + 3 * e.alternatives.size()];
		packed[0] = e.dx;
		packed[1] = e.dy;
		packed[2] = e.votes;
		packed[3] = e.support;
		packed[4] = e.spread;
		for (int j = 0; j < e.alternatives.size(); j++)
			System.arraycopy(e.alternatives.get(j), 0, packed, 5 + 3 * j, 3);
		return packed;
	}

	static TranslationEstimate unpack(final double[] e) {
		final List<double[]> alternatives = new ArrayList<>();
		for (int j = 5; j + 2 < e.length; j += 3) alternatives.add(java.util.Arrays.copyOfRange(e, j, j + 3));
		return new TranslationEstimate(e[0], e[1], (int) e[2], (int) e[3], e[4], alternatives);
	}
}
