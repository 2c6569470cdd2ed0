package org.overlaplens.sift;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertNotSame;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.ObjectInputStream;
import java.io.ObjectOutputStream;
import java.lang.reflect.Field;
import java.lang.reflect.Modifier;

import org.junit.jupiter.api.Test;

class SiftParametersTest {

	/** Every setting changed from its default, so a setting that copy or serialisation loses shows. */
	static SiftParameters changed() throws Exception {
		final SiftParameters p = new SiftParameters();
		for (final Field f : SiftParameters.class.getFields()) {
			if (Modifier.isStatic(f.getModifiers())) continue;
			if (f.getType() == double.class) f.setDouble(p, f.getDouble(p) + 0.25);
			else if (f.getType() == int.class) f.setInt(p, f.getInt(p) - 1);
			else if (f.getType() == boolean.class) f.setBoolean(p, !f.getBoolean(p));
			else if (f.getType() == FeatureSource.class) f.set(p, FeatureSource.MPICBG);
			else throw new AssertionError("the test does not know how to change " + f);
		}
		return p;
	}

	static void assertSameSettings(final SiftParameters a, final SiftParameters b) throws Exception {
		for (final Field f : SiftParameters.class.getFields())
			if (!Modifier.isStatic(f.getModifiers())) assertEquals(f.get(a), f.get(b), f.getName());
	}

	@Test
	void copyCarriesEverySettingAndIsIndependent() throws Exception {
		final SiftParameters p = changed();
		final SiftParameters c = p.copy();
		assertNotSame(p, c);
		assertSameSettings(p, c);
		c.steps = 5;
		assertNotEquals(5, p.steps);
	}

	/** The Spark job sends the driver's settings to its executors by Java serialisation. */
	@Test
	void serialisationCarriesEverySetting() throws Exception {
		final SiftParameters p = changed();
		final ByteArrayOutputStream bytes = new ByteArrayOutputStream();
		try (ObjectOutputStream out = new ObjectOutputStream(bytes)) {
			out.writeObject(p);
		}
		try (ObjectInputStream in = new ObjectInputStream(new ByteArrayInputStream(bytes.toByteArray()))) {
			assertSameSettings(p, (SiftParameters) in.readObject());
		}
	}

	@Test
	void defaultsAreValidAndBoundsAreChecked() {
		new SiftParameters().validate();
		assertEquals(SiftParameters.UPRIGHT, new SiftParameters().upright);
		final SiftParameters p = new SiftParameters();
		p.fdBins = 1;
		assertThrows(IllegalArgumentException.class, p::validate);
	}
}
