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
}
