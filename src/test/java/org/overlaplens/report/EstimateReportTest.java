package org.overlaplens.report;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;

import org.junit.jupiter.api.Test;

/** report.html's page: the footer names the software, pairs are named by their tiles. */
class EstimateReportTest {

	@Test
	void theFooterShowsTheSoftware() {
		final Map<String, Object> result = new LinkedHashMap<>();
		final Map<String, Object> sw = new LinkedHashMap<>();
		sw.put("name", "OverlapLens");
		sw.put("version", "1.2.0");
		sw.put("commit", "abc1234");
		result.put("software", sw);
		assertEquals("Written by OverlapLens 1.2.0 (commit abc1234).", EstimateReport.footer(result));
		assertTrue(EstimateReport.footer(new LinkedHashMap<>()).startsWith("Written by OverlapLens "));
	}

	@Test
	void pairLabelsAreNamedByTitleAndOid() {
		assertEquals("T9", EstimateReport.pairName("T9", Collections.<String> emptyList()), "unknown index: left as it is");
		assertEquals("x", EstimateReport.pairName("x", Arrays.asList()));
	}

	@Test
	void pairLabelsGetTheTilesNames() {
		assertEquals("a (oid 5) - b (oid 6)", EstimateReport.pairName("T0T1", Arrays.asList("a (oid 5)", "b (oid 6)")));
		assertEquals("a (oid 5) - b (oid 6)", EstimateReport.pairName("T0,T1", Arrays.asList("a (oid 5)", "b (oid 6)")));
	}
}
