package org.overlaplens.trakem2;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.charset.StandardCharsets;

import com.code_intelligence.jazzer.junit.FuzzTest;

/**
 * The NonLinearTransform data-string parser refuses with its documented IllegalArgumentException only,
 * and what it accepts formats back to a string that parses to the same transform. Seed corpus in
 * src/test/resources/.../NonLinearTransformFuzzTestInputs; fuzz for real with
 * {@code JAZZER_FUZZ=1 mvn -B test -Dtest=NonLinearTransformFuzzTest}.
 */
class NonLinearTransformFuzzTest {

	@FuzzTest(maxDuration = "60s")
	void parse(final byte[] data) {
		final NonLinearTransform t;
		try {
			t = NonLinearTransform.parse(new String(data, StandardCharsets.UTF_8));
		}
		catch (final IllegalArgumentException expected) {
			return;
		}
		t.apply(t.width() / 2.0, t.height() / 3.0, new double[2]);
		assertEquals(t, NonLinearTransform.parse(t.format()), "format() then parse() is the same transform");
	}
}
