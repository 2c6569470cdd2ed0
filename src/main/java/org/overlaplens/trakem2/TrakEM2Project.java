package org.overlaplens.trakem2;

import java.nio.charset.Charset;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

/**
 * A TrakEM2 project as read by {@link TrakEM2ProjectReader}: what OverlapLens needs to know, plus the
 * exact text of the file, so {@link TrakEM2ProjectWriter} can change it in place.
 */
public final class TrakEM2Project {

	public final Path file;
	/** Attributes of {@code <project>}; null where absent. */
	public final String unuid, mipmapsFolder, storageFolder;
	/** The project's mesh_resolution, or -1 when absent. */
	public final int meshResolution;
	private final List<TrakEM2Layer> layers;

	/** The decoded text, its charset, whether the file was gzipped, and where its elements are. */
	final String text;
	final Charset charset;
	final boolean gzipped;
	final XmlTextScanner.Result scan;
	/** Index of the {@code <project>} start tag among all start tags. */
	final int projectElementIndex;

	TrakEM2Project(final Path file, final String unuid, final String mipmapsFolder, final String storageFolder,
		final int meshResolution, final List<TrakEM2Layer> layers, final String text, final Charset charset,
		final boolean gzipped, final XmlTextScanner.Result scan, final int projectElementIndex)
	{
		this.file = file;
		this.unuid = unuid;
		this.mipmapsFolder = mipmapsFolder;
		this.storageFolder = storageFolder;
		this.meshResolution = meshResolution;
		this.layers = Collections.unmodifiableList(new ArrayList<>(layers));
		this.text = text;
		this.charset = charset;
		this.gzipped = gzipped;
		this.scan = scan;
		this.projectElementIndex = projectElementIndex;
	}

	/** The layers in document order. */
	public List<TrakEM2Layer> layers() {
		return layers;
	}

	/** All patches of all layers, in document order. */
	public List<TrakEM2Patch> patches() {
		final List<TrakEM2Patch> all = new ArrayList<>();
		for (final TrakEM2Layer l : layers) all.addAll(l.patches());
		return all;
	}

	/** The patch with this oid, or null. */
	public TrakEM2Patch patch(final String oid) {
		for (final TrakEM2Layer l : layers) for (final TrakEM2Patch p : l.patches()) if (p.oid.equals(oid)) return p;
		return null;
	}
}
