package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.overlaplens.match.PointMatch;

class FitPipelineTest {

	@Test
	void initialOffsetsAreMedianDisplacementsChainedFromTheFixedTile() {
		final List<PointMatch> m = new ArrayList<>();
		// A -> B: offset_B = offset_A + (a - b) = (900, 2); B -> C: (0, 800); one gross outlier per pair
		for (int i = 0; i < 9; i++) {
			m.add(new PointMatch("A", 950 + i, 100 + 10 * i, "B", 50 + i, 98 + 10 * i));
			m.add(new PointMatch("C", 10 + 5 * i, 20, "B", 10 + 5 * i, 820));
		}
		m.add(new PointMatch("A", 950, 100, "B", 10, 10));
		m.add(new PointMatch("C", 10, 20, "B", 100, 100));
		final Map<String, double[]> off = FitPipeline.initialOffsets(m, "A");
		assertEquals(0, off.get("A")[0], 0);
		assertEquals(900, off.get("B")[0], 1e-12);
		assertEquals(2, off.get("B")[1], 1e-12);
		assertEquals(900, off.get("C")[0], 1e-12);
		assertEquals(802, off.get("C")[1], 1e-12);
	}
}
