package org.overlaplens.spark;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.apache.spark.SparkConf;
import org.apache.spark.scheduler.SparkListenerExecutorAdded;
import org.apache.spark.scheduler.SparkListenerExecutorRemoved;
import org.apache.spark.scheduler.cluster.ExecutorInfo;
import org.junit.jupiter.api.Test;

/** What the driver heard of its executors: cores of those alive, and the lost ones with host and reason. */
class ExecutorLogTest {

	private static ExecutorInfo info(final String host, final int cores) {
		return new ExecutorInfo(host, cores, scala.collection.immutable.Map$.MODULE$.<String, String> empty());
	}

	@Test
	void countsTheCoresOfLiveExecutorsAndSaysWhyOnesWereLost() {
		final ExecutorLog log = new ExecutorLog(new SparkConf(false));
		assertSame(log, ExecutorLog.current());
		log.onExecutorAdded(new SparkListenerExecutorAdded(1, "0", info("hostA", 1)));
		log.onExecutorAdded(new SparkListenerExecutorAdded(2, "1", info("hostB", 3)));
		assertEquals(4, log.aliveCores());
		assertEquals("[0, 1]", log.aliveExecutors().toString());
		assertEquals("", log.lost());
		log.onExecutorRemoved(new SparkListenerExecutorRemoved(3, "1", "Command exited with code 137"));
		assertEquals(1, log.aliveCores());
		assertEquals("[0]", log.aliveExecutors().toString());
		assertEquals("executor 1 on hostB: Command exited with code 137", log.lost());
		final Map<String, Object> m = new LinkedHashMap<>();
		log.describe(m);
		assertEquals(1, m.get("executor_cores"));
		final List<?> all = (List<?>) m.get("executors");
		assertEquals(2, all.size());
		assertEquals("{id=1, host=hostB, cores=3, alive=false}", all.get(1).toString());
		assertTrue(m.containsKey("executors_lost"), m.toString());
	}

	@Test
	void registersItselfOnceBesideOtherListeners() {
		final SparkConf conf = new SparkConf(false).set("spark.extraListeners", "a.B");
		ExecutorLog.register(conf);
		ExecutorLog.register(conf);
		assertEquals("a.B," + ExecutorLog.class.getName(), conf.get("spark.extraListeners"));
	}
}
