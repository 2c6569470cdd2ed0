package org.overlaplens.report;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;

import org.junit.jupiter.api.Test;

/** The residual tables per tile and per pair: long ones sorted worst first, highlights following their rows. */
class ResidualTablesTest {

	/** Hundreds of tiles: the per-tile residual rows sorted by after median, worst first; highlights follow. */
	@Test
	void aLongResidualTableIsSortedWorstFirst() {
		final List<List<String>> rows = new ArrayList<>();
		for (int i = 0; i < 400; i++) rows.add(Arrays.asList("tile " + i, "10", "1.000", "2.000", i == 7 ? "" : String
			.format(java.util.Locale.ROOT, "%.3f", (i * 37 % 400) / 100.0), "0.500"));
		final java.util.Set<Integer> high = new java.util.HashSet<>(Collections.singleton(11)); // 11 * 37 % 400 = 7
		ResidualTables.worstFirst(rows, high);
		assertEquals("3.990", rows.get(0).get(4));
		for (int i = 1; i < 399; i++) assertTrue(Double.parseDouble(rows.get(i - 1).get(4)) >= Double.parseDouble(rows
			.get(i).get(4)), "row " + i);
		assertEquals("tile 7", rows.get(399).get(0), "no after median: last");
		assertEquals(1, high.size());
		assertEquals("tile 11", rows.get(high.iterator().next()).get(0));
		final List<List<String>> few = new ArrayList<>(rows.subList(390, 400));
		final List<List<String>> copy = new ArrayList<>(few);
		ResidualTables.worstFirst(few, new java.util.HashSet<>());
		assertEquals(copy, few, "a short table keeps the project's order");
	}
}
