package org.overlaplens.io;

import org.overlaplens.match.PointMatch;

import java.nio.charset.StandardCharsets;

import org.overlaplens.OverlapLensException;

import com.code_intelligence.jazzer.junit.FuzzTest;

/**
 * Nothing but OverlapLensException may escape the matches.csv reader. The normal test run replays the seed
 * corpus in src/test/resources/.../MatchesCsvFuzzTestInputs; fuzz for real with
 * {@code JAZZER_FUZZ=1 mvn -B test -Dtest=MatchesCsvFuzzTest}.
 */
class MatchesCsvFuzzTest {

	@FuzzTest(maxDuration = "60s")
	void parse(final byte[] data) {
		try {
			MatchesCsv.parse(new String(data, StandardCharsets.UTF_8), "fuzz.csv");
		}
		catch (final OverlapLensException expected) {
			// a clean refusal is fine
		}
	}
}
