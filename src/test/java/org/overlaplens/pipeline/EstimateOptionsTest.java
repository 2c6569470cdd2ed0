package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.lang.reflect.Field;
import java.lang.reflect.Modifier;
import java.nio.file.Paths;
import java.util.Arrays;
import java.util.Objects;

import org.junit.jupiter.api.Test;

class EstimateOptionsTest {

	/** Every public field gets a value other than its default, so a field copy() forgets shows. */
	@Test
	void copyCarriesEveryOption() throws Exception {
		final EstimateOptions o = new EstimateOptions();
		for (final Field f : EstimateOptions.class.getFields()) {
			if (Modifier.isStatic(f.getModifiers())) continue;
			final Class<?> t = f.getType();
			final Object v;
			if (t == double.class) v = 12.5;
			else if (t == int.class) v = 7;
			else if (t == long.class) v = 9L;
			else if (t == Double.class) v = 3.0;
			else if (t == String.class) v = "x-" + f.getName();
			else if (t == int[].class) v = new int[] { 2, 1 };
			else if (t == java.nio.file.Path.class) v = Paths.get("p-" + f.getName());
			else if (t == SweepRange.class) v = new SweepRange(-1, 1, 0.5);
			else if (t == java.util.List.class) v = Arrays.asList("a", "b");
			else throw new AssertionError("the test does not know how to set " + f);
			f.set(o, v);
		}
		final EstimateOptions c = o.copy();
		for (final Field f : EstimateOptions.class.getFields()) {
			if (Modifier.isStatic(f.getModifiers())) continue;
			assertTrue(Objects.deepEquals(f.get(o), f.get(c)), f.getName() + " copied");
		}
		assertNotSame(o.tiles, c.tiles, "arrays are not shared");
		assertEquals(o.toMap(), c.toMap());
	}

	@Test
	void validateBoundsEveryOptionNamingIt() {
		new EstimateOptions().validate();
		final String[][] cases = { { "offsetTolerance", "30000", "--offset-tolerance" }, { "folds", "1000000", "--folds" },
			{ "folds", "1", "--folds" }, { "lambda", "NaN", "--lambda" }, { "norm", "-1", "--norm" },
			{ "threads", "0", "--threads" }, { "window", "Infinity", "--window" } };
		for (final String[] c : cases) {
			final EstimateOptions o = new EstimateOptions();
			try {
				final Field f = EstimateOptions.class.getField(c[0]);
				if (f.getType() == int.class) f.setInt(o, Integer.parseInt(c[1]));
				else f.setDouble(o, Double.parseDouble(c[1]));
			}
			catch (final ReflectiveOperationException e) {
				throw new AssertionError(e);
			}
			final org.overlaplens.OverlapLensException e = org.junit.jupiter.api.Assertions.assertThrows(
				org.overlaplens.OverlapLensException.class, o::validate, c[0]);
			assertTrue(e.getMessage().startsWith(c[2]), e.getMessage());
		}
		final EstimateOptions s = new EstimateOptions();
		s.sweepDx = SweepRange.parse("--sweep-dx", "0:1:1e-300");
		s.sweepDy = SweepRange.parse("--sweep-dy", "0:0:1");
		assertTrue(org.junit.jupiter.api.Assertions.assertThrows(org.overlaplens.OverlapLensException.class, s::validate)
			.getMessage().contains("at most 10000"));
		final EstimateOptions t = new EstimateOptions();
		t.offsetTolerance = 300;
		t.validate();
		assertTrue(org.junit.jupiter.api.Assertions.assertThrows(org.overlaplens.OverlapLensException.class,
			() -> t.validateAgainst(512, 512)).getMessage().contains("half the 512 x 512 px tile"));
		t.validateAgainst(2048, 2048);
	}
}
