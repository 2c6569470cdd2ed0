package org.overlaplens.spark;

import java.io.Serializable;
import java.util.ArrayList;
import java.util.List;

import org.overlaplens.match.TileGeometry;

/** A tile's geometry in a form executors receive (TileGeometry itself is not serializable). */
final class TileSpec implements Serializable {

	private static final long serialVersionUID = 1L;

	final String id;
	final double width, height;
	final double[] affine;

	TileSpec(final TileGeometry t) {
		id = t.id;
		width = t.width;
		height = t.height;
		affine = t.affine();
	}

	TileGeometry geometry() {
		return new TileGeometry(id, width, height, affine.clone());
	}

	static ArrayList<TileSpec> of(final List<TileGeometry> tiles) {
		final ArrayList<TileSpec> out = new ArrayList<>();
		for (final TileGeometry t : tiles) out.add(new TileSpec(t));
		return out;
	}
}
