package org.overlaplens.trakem2;

import java.nio.file.Paths;

import org.overlaplens.OverlapLensException;

import com.code_intelligence.jazzer.junit.FuzzTest;

/**
 * Nothing but OverlapLensException may escape the project reader, and what it accepts must be usable:
 * every patch's placement and every coordinate transform evaluate or refuse with the documented
 * IllegalArgumentException. The normal test run replays the seed corpus in
 * src/test/resources/.../TrakEM2ProjectReaderFuzzTestInputs (a real project from TrakEM2ProjectCreator, a
 * gzipped one, one with transforms); fuzz for real with
 * {@code JAZZER_FUZZ=1 mvn -B test -Dtest=TrakEM2ProjectReaderFuzzTest}.
 */
class TrakEM2ProjectReaderFuzzTest {

	@FuzzTest(maxDuration = "60s")
	void parse(final byte[] data) {
		final TrakEM2Project p;
		try {
			p = TrakEM2ProjectReader.parse(Paths.get("/nonexistent/fuzz.xml"), data);
		}
		catch (final OverlapLensException expected) {
			return; // a clean refusal
		}
		for (final TrakEM2Patch patch : p.patches()) {
			patch.affine();
			for (final CoordinateTransformSpec ct : patch.transforms) {
				try {
					CoordinateTransforms.toPointMap(ct).apply(1, 2, new double[2]);
				}
				catch (final IllegalArgumentException documented) {
					// a class or data string OverlapLens cannot evaluate
				}
			}
		}
	}
}
