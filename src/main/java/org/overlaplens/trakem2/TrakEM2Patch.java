package org.overlaplens.trakem2;

import java.nio.file.Path;
import java.util.Collections;
import java.util.List;

/** A {@code <t2_patch>}: one image tile, its placement and its coordinate transforms, as read. */
public final class TrakEM2Patch {

	public final String oid, title;
	/** The image file (relative file_path resolved against the XML's folder), without a slice suffix. */
	public final Path imagePath;
	/** N of a {@code -----#slice=N} suffix, or -1 when the image is not a stack slice. */
	public final int sliceIndex;
	/** Source image size (o_width, o_height) and the size on screen (width, height: the CT's box). */
	public final int oWidth, oHeight;
	public final double width, height;
	/** transform="matrix(a,b,c,d,e,f)": x_w = a x + c y + e, y_w = b x + d y + f. */
	private final double[] affine;
	public final int type;
	public final double min, max;
	/** Mesh resolution (mres, else the project's mesh_resolution, else 32). */
	public final int mres;
	/** ct_id, or null when absent. */
	public final String ctId;
	/** The patch's coordinate transform children (usually none or one). */
	public final List<CoordinateTransformSpec> transforms;
	/** Line of the start tag, for messages. */
	public final int line;
	/** Index of the start tag among all start tags of the document. */
	final int elementIndex;

	TrakEM2Patch(final String oid, final String title, final Path imagePath, final int sliceIndex, final int oWidth,
		final int oHeight, final double width, final double height, final double[] affine, final int type,
		final double min, final double max, final int mres, final String ctId,
		final List<CoordinateTransformSpec> transforms, final int line, final int elementIndex)
	{
		this.oid = oid;
		this.title = title;
		this.imagePath = imagePath;
		this.sliceIndex = sliceIndex;
		this.oWidth = oWidth;
		this.oHeight = oHeight;
		this.width = width;
		this.height = height;
		this.affine = affine.clone();
		this.type = type;
		this.min = min;
		this.max = max;
		this.mres = mres;
		this.ctId = ctId;
		this.transforms = Collections.unmodifiableList(transforms);
		this.line = line;
		this.elementIndex = elementIndex;
	}

	/** {a, b, c, d, e, f} of the patch's affine (a copy). */
	public double[] affine() {
		return affine.clone();
	}

	public boolean hasCoordinateTransform() {
		return !transforms.isEmpty();
	}

	@Override
	public String toString() {
		return "patch " + oid + " (" + title + ")";
	}
}
