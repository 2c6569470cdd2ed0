package org.overlaplens.pipeline;

import java.util.List;

import org.overlaplens.match.Overlap;
import org.overlaplens.trakem2.TrakEM2Patch;

/**
 * The one way a tile is named on the page, on the console and in messages: its TrakEM2 title (the image file's
 * name when the patch has none) with its oid, "tile_r0_c0 (oid 5)"; a pair is "A - B". The index that --tiles
 * takes is shown only where it is asked for (the tile table, --list-tiles).
 */
final class TileName {

	private TileName() {}

	static String of(final TrakEM2Patch p) {
		final String title = p.title == null || p.title.trim().isEmpty() ? String.valueOf(p.imagePath.getFileName()) :
			p.title;
		return title + " (oid " + p.oid + ")";
	}

	/** Each patch's name, in the patches' order. */
	static List<String> all(final List<TrakEM2Patch> patches) {
		final List<String> names = new java.util.ArrayList<>();
		for (final TrakEM2Patch p : patches) names.add(of(p));
		return names;
	}

	/** The two tiles of an overlap, fixed-side first. */
	static String pair(final Overlap o, final List<TrakEM2Patch> patches) {
		return pair(patches.get(o.index(0)), patches.get(o.index(1)));
	}

	static String pair(final TrakEM2Patch a, final TrakEM2Patch b) {
		return of(a) + " - " + of(b);
	}
}
