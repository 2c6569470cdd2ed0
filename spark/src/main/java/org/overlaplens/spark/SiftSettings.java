package org.overlaplens.spark;

import java.io.Serializable;
import java.lang.reflect.Field;
import java.lang.reflect.Modifier;
import java.util.LinkedHashMap;
import java.util.Map;

import org.overlaplens.sift.SiftParameters;

/** The driver's SIFT settings for executors: SiftParameters' public fields (all primitives), copied by name. */
final class SiftSettings implements Serializable {

	private static final long serialVersionUID = 1L;

	private final LinkedHashMap<String, Object> values = new LinkedHashMap<>();

	SiftSettings(final SiftParameters p) {
		try {
			for (final Field f : fields())
				values.put(f.getName(), f.get(p));
		}
		catch (final IllegalAccessException e) {
			throw new IllegalStateException(e);
		}
	}

	SiftParameters parameters() {
		final SiftParameters p = new SiftParameters();
		try {
			for (final Field f : fields())
				f.set(p, values.get(f.getName()));
		}
		catch (final IllegalAccessException e) {
			throw new IllegalStateException(e);
		}
		return p;
	}

	private static Iterable<Field> fields() {
		final Map<String, Field> out = new LinkedHashMap<>();
		for (final Field f : SiftParameters.class.getFields()) {
			final int m = f.getModifiers();
			if (Modifier.isStatic(m) || Modifier.isFinal(m)) continue;
			if (!f.getType().isPrimitive() && f.getType() != String.class)
				throw new IllegalStateException("SiftParameters." + f.getName() + " cannot be sent to executors");
			out.put(f.getName(), f);
		}
		return out.values();
	}
}
