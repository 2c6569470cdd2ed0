package org.overlaplens.spark;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;

import org.junit.jupiter.api.Test;

/**
 * The executor's error inside the text of a job Spark aborted itself (a task excluded on every executor
 * carries no cause, only "Most recent failure:" and the failure's text). The matching itself is compared
 * with one machine's in SparkEstimateTest and SparkClusterTest.
 */
class SparkMatchingTest {

	@Test
	void findsTheExecutorsMessageInSparksText() {
		final String spark = "Job aborted due to stage failure: \nAborting TaskSet 0.0 because task 0 (partition 0)\n" +
			"cannot run anywhere due to node and executor excludeOnFailure.\nMost recent failure:\n" +
			"org.overlaplens.OverlapLensException: /data/t.tif: no such image file (executor 1 on host h; every " +
			"executor must see ...)\n\tat org.overlaplens.spark.TileTask.extract(TileTask.java:60)\n";
		assertEquals("/data/t.tif: no such image file (executor 1 on host h; every executor must see ...)", SparkMatching
			.quoted(spark));
		assertNull(SparkMatching.quoted("Job aborted due to stage failure: Task 0 failed 4 times; java.io.IOException"));
		assertNull(SparkMatching.quoted(null));
	}

	/** The executors' estimates keep their comparable peaks (a 40x40 layer lost 30 offset warnings without them). */
	@Test
	void aTranslationEstimateCrossesToTheDriverWithItsComparablePeaks() {
		final org.overlaplens.match.TranslationEstimate e = new org.overlaplens.match.TranslationEstimate(0.2, 0.1, 300,
			90, 0.4, java.util.Arrays.asList(new double[] { -40.8, -12.9, 85 }, new double[] { 9.5, -6.7, 80 }));
		final org.overlaplens.match.TranslationEstimate back = SparkMatching.unpack(SparkMatching.pack(e));
		assertEquals(e.toString(), back.toString());
		assertEquals(2, back.alternatives.size());
		assertEquals(-12.9, back.alternatives.get(0)[1], 0);
		assertEquals(80, back.alternatives.get(1)[2], 0);
		assertEquals(0, SparkMatching.unpack(SparkMatching.pack(new org.overlaplens.match.TranslationEstimate(1, 2, 3, 3,
			0.5))).alternatives.size());
	}

	/** An executor's error reaches the driver as its own one line and of its own kind (Spark wraps it). */
	@Test
	void anExecutorsErrorKeepsItsKind() {
		final org.overlaplens.OverlapLensException executor = new org.overlaplens.OverlapLensException(
			org.overlaplens.OverlapLensException.Kind.NOT_CONVERGED, "/data/t.tif: the fit did not converge");
		final org.overlaplens.OverlapLensException e = org.junit.jupiter.api.Assertions.assertThrows(
			org.overlaplens.OverlapLensException.class, () -> new SparkMatching(null).action(() -> {
				throw new RuntimeException(new org.apache.spark.SparkException("Job aborted due to stage failure", executor));
			}));
		assertEquals(org.overlaplens.OverlapLensException.Kind.NOT_CONVERGED, e.kind());
		assertEquals(executor.getMessage(), e.getMessage());
	}
}
