package org.overlaplens.trakem2;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.overlaplens.util.Json;

class NonLinearTransformTest {

	/** x' = 3 + 2x - y + 0.001 x^2, y' = -1 + 0.5 y + 0.0001 x y written exactly (normMean 0, normVar 1). */
	private static NonLinearTransform explicitQuadratic() {
		final double[][] b = { { 2, 0 }, { -1, 0.5 }, { 0.001, 0 }, { 0, 0.0001 }, { 0, 0 }, { 0.03, -0.01 } };
		final double[] mean = new double[6], var = { 1, 1, 1, 1, 1, 0 };
		return new NonLinearTransform(2, b, mean, var, 100, 80);
	}

	@Test
	void evaluatesTheFeaturesOfTheSpec() {
		final double[] o = new double[2];
		explicitQuadratic().apply(10, 20, o);
		assertEquals(3 + 20 - 20 + 0.1, o[0], 1e-12);
		assertEquals(-1 + 10 + 0.02, o[1], 1e-12);
	}

	@Test
	void formatsIntegersWithoutPointAndParsesBack() {
		final NonLinearTransform t = explicitQuadratic();
		final String s = t.format();
		assertTrue(s.startsWith("2 6 2.0 0.0 -1.0 0.5 0.001 0.0 0.0 1.0E-4 "), s);
		assertTrue(s.endsWith(" 1.0 0.0 100 80 "), s);
		assertEquals(4 + 4 * 6, s.trim().split(" ").length);
		assertEquals(t, NonLinearTransform.parse(s));
		assertEquals(t, NonLinearTransform.parse(s.trim()));
	}

	@Test
	void rejectsMalformedStringsNamingTheField() {
		final String good = explicitQuadratic().format().trim();
		assertTrue(assertThrows(IllegalArgumentException.class, () -> NonLinearTransform.parse(" " + good))
			.getMessage().contains("starts with a space"));
		assertTrue(assertThrows(IllegalArgumentException.class, () -> NonLinearTransform.parse(good.replaceFirst(" ", "  ")))
			.getMessage().contains("double space"));
		assertTrue(assertThrows(IllegalArgumentException.class, () -> NonLinearTransform.parse("2.0" + good.substring(1)))
			.getMessage().contains("field 1 (degree)"));
		assertTrue(assertThrows(IllegalArgumentException.class, () -> NonLinearTransform.parse(good.replace(" 6 ", " 7 ")))
			.getMessage().contains("field 2"));
		assertTrue(assertThrows(IllegalArgumentException.class, () -> NonLinearTransform.parse(good + " 5"))
			.getMessage().contains("needs 28 fields, found 29"));
		assertTrue(assertThrows(IllegalArgumentException.class, () -> NonLinearTransform.parse(good.replace("-1.0", "abc")))
			.getMessage().contains("field 5 (b1.x)"));
		assertTrue(assertThrows(IllegalArgumentException.class, () -> NonLinearTransform.parse(good.replace(" 100 80", " 100.0 80")))
			.getMessage().contains("(width)"));
	}

	@SuppressWarnings("unchecked")
	@Test
	void realCalibrationsParseEvaluateAndReEmitIdentically() throws Exception {
		final Path file = Paths.get("../shared/data/render-lens-calibrations/calibrations.json");
		Assumptions.assumeTrue(Files.isRegularFile(file), "../shared/data absent: skipping real calibrations");
		final Map<String, Object> root = (Map<String, Object>) Json.parse(
			new String(Files.readAllBytes(file), StandardCharsets.UTF_8));
		final List<Object> cals = (List<Object>) root.get("calibrations");
		int n = 0;
		for (final Object c : cals) {
			final List<Object> specs = (List<Object>) ((Map<String, Object>) ((Map<String, Object>) c).get("content")).get("specList");
			for (final Object o : specs) {
				final Map<String, Object> spec = (Map<String, Object>) o;
				if (!NonLinearTransform.MPICBG_CLASS_NAME.equals(spec.get("className"))) continue;
				final String data = (String) spec.get("dataString");
				final NonLinearTransform t = NonLinearTransform.parse(data);
				assertEquals(5, t.degree());
				assertEquals(data, t.format(), "re-emitted data string differs");
				assertEquals(t, NonLinearTransform.parse(t.format()));
				// plausible: near identity up to an affine part; the non-affine part is a few pixels
				final double nonAffine = nonAffinePart(t);
				assertTrue(nonAffine > 0.5 && nonAffine < 40, "non-affine part " + nonAffine + " px");
				n++;
			}
		}
		assertEquals(42, n);
	}

	/** Max distance from the affine map through three corners, over a grid of the frame. */
	private static double nonAffinePart(final NonLinearTransform t) {
		final double w = t.width(), h = t.height();
		final double[] p00 = new double[2], p10 = new double[2], p01 = new double[2], q = new double[2];
		t.apply(0, 0, p00);
		t.apply(w, 0, p10);
		t.apply(0, h, p01);
		double max = 0;
		for (int j = 0; j <= 20; j++) for (int i = 0; i <= 20; i++) {
			final double u = i / 20.0, v = j / 20.0;
			t.apply(u * w, v * h, q);
			final double ax = p00[0] + u * (p10[0] - p00[0]) + v * (p01[0] - p00[0]);
			final double ay = p00[1] + u * (p10[1] - p00[1]) + v * (p01[1] - p00[1]);
			max = Math.max(max, Math.hypot(q[0] - ax, q[1] - ay));
			// near identity: no point moves by more than a few percent of the frame
			assertTrue(Math.hypot(q[0] - u * w, q[1] - v * h) < 0.05 * w, "far from identity");
		}
		return max;
	}
}
