package org.overlaplens.testmontage;

import java.nio.file.Path;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/** What {@link MontageRenderer} wrote and the truth behind it (K and centre as in result.json, eq. 1-2). */
final class RenderedMontage {

	final Path folder, project;
	final double k, centerX, centerY;
	final int tileWidth, tileHeight;
	/** Patch oids in document order (the first is the tile estimate holds fixed). */
	final List<String> oids;
	/** True and written world offsets by oid. */
	final Map<String, double[]> offsets, xmlOffsets;

	RenderedMontage(final Path folder, final Path project, final double k, final double centerX, final double centerY,
		final int tileWidth, final int tileHeight, final List<String> oids, final double[][] offsets,
		final double[][] xmlOffsets)
	{
		this.folder = folder;
		this.project = project;
		this.k = k;
		this.centerX = centerX;
		this.centerY = centerY;
		this.tileWidth = tileWidth;
		this.tileHeight = tileHeight;
		this.oids = Collections.unmodifiableList(oids);
		final Map<String, double[]> t = new LinkedHashMap<>(), x = new LinkedHashMap<>();
		for (int i = 0; i < oids.size(); i++) {
			t.put(oids.get(i), offsets[i].clone());
			x.put(oids.get(i), xmlOffsets[i].clone());
		}
		this.offsets = Collections.unmodifiableMap(t);
		this.xmlOffsets = Collections.unmodifiableMap(x);
	}
}
