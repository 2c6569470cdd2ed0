package org.overlaplens.spark;

import java.io.Serializable;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import org.overlaplens.sift.Feature;

/**
 * One tile's features as flat arrays: what executors keep and shuffle between the extraction and the pairs; and
 * the SHA-256 of its image, hashed by the executor that read it (result.json's image_sha256).
 */
final class FeatureBlock implements Serializable {

	private static final long serialVersionUID = 1L;

	final int tile;
	final double[] x, y, scale, orientation;
	/** The descriptors one after another, {@code length} bytes each. */
	final byte[] descriptors;
	final int length;
	final String imageSha256;

	FeatureBlock(final int tile, final List<Feature> features, final String imageSha256) {
		this.tile = tile;
		this.imageSha256 = imageSha256;
		final int n = features.size();
		x = new double[n];
		y = new double[n];
		scale = new double[n];
		orientation = new double[n];
		length = n == 0 ? 0 : features.get(0).descriptor.length;
		descriptors = new byte[n * length];
		for (int i = 0; i < n; i++) {
			final Feature f = features.get(i);
			x[i] = f.x;
			y[i] = f.y;
			scale[i] = f.scale;
			orientation[i] = f.orientation;
			System.arraycopy(f.descriptor, 0, descriptors, i * length, length);
		}
	}

	int size() {
		return x.length;
	}

	/** The features again, bit for bit and in the same order. */
	List<Feature> features() {
		final List<Feature> out = new ArrayList<>(x.length);
		for (int i = 0; i < x.length; i++)
			out.add(new Feature(x[i], y[i], scale[i], orientation[i], Arrays.copyOfRange(descriptors, i * length, (i + 1) *
				length)));
		return out;
	}
}
