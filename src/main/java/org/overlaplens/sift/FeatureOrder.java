package org.overlaplens.sift;

import java.util.Comparator;

/** The deterministic order of extracted features: by y, x, scale, orientation, then descriptor bytes. */
public final class FeatureOrder implements Comparator<Feature> {

	public static final FeatureOrder INSTANCE = new FeatureOrder();

	private FeatureOrder() {}

	@Override
	public int compare(final Feature a, final Feature b) {
		int c = Double.compare(a.y, b.y);
		if (c != 0) return c;
		c = Double.compare(a.x, b.x);
		if (c != 0) return c;
		c = Double.compare(a.scale, b.scale);
		if (c != 0) return c;
		c = Double.compare(a.orientation, b.orientation);
		if (c != 0) return c;
		final int n = Math.min(a.descriptor.length, b.descriptor.length);
		for (int i = 0; i < n; i++) {
			c = Integer.compare(a.descriptor[i] & 0xff, b.descriptor[i] & 0xff);
			if (c != 0) return c;
		}
		return Integer.compare(a.descriptor.length, b.descriptor.length);
	}
}
