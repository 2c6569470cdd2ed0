package org.overlaplens.render;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Map;

import org.overlaplens.OverlapLensException;

/**
 * A tile's transforms split the way TrakEM2 holds a patch: the leaves applied first that are not affine (a lens
 * correction, a warp) and the affine that follows them, the product of the trailing {@code AffineModel2D} and
 * {@code TranslationModel2D} leaves (mpicbg data strings: "m00 m10 m01 m11 m02 m12" and "tx ty"). The affine is
 * {a, b, c, d, e, f} with x_w = a x + c y + e, y_w = b x + d y + f, as a TrakEM2 patch's transform attribute.
 */
public final class TilePlacementSpec {

	public static final String AFFINE = "mpicbg.trakem2.transform.AffineModel2D";
	public static final String TRANSLATION = "mpicbg.trakem2.transform.TranslationModel2D";
	/** TrakEM2's and mpicbg's class of the same lens-correction data string. */
	public static final String TRAKEM2_LENS = "lenscorrection.NonLinearTransform",
		MPICBG_LENS = "mpicbg.trakem2.transform.NonLinearCoordinateTransform";

	/** Leaves before the affine part, in order (empty for a tile placed by affines only). */
	public final List<TransformSpec> nonAffine;
	public final double[] affine;

	private TilePlacementSpec(final List<TransformSpec> nonAffine, final double[] affine) {
		this.nonAffine = Collections.unmodifiableList(nonAffine);
		this.affine = affine;
	}

	public static TilePlacementSpec of(final TileSpec tile, final Map<String, TransformSpec> shared, final Object file) {
		final String where = "tile " + tile.tileId;
		final List<TransformSpec> leaves = tile.transforms.leaves(shared, file, where);
		int first = leaves.size();
		while (first > 0 && isAffine(leaves.get(first - 1))) first--;
		double[] a = { 1, 0, 0, 1, 0, 0 };
		for (int i = first; i < leaves.size(); i++) a = then(a, affine(leaves.get(i), file, where));
		return new TilePlacementSpec(new ArrayList<>(leaves.subList(0, first)), a);
	}

	public static boolean isAffine(final TransformSpec leaf) {
		return AFFINE.equals(leaf.className()) || TRANSLATION.equals(leaf.className());
	}

	/** A lens correction: labelled "lens" (render's convention) or of the NonLinearTransform classes. */
	public static boolean isLensCorrection(final TransformSpec leaf) {
		return leaf.labels().contains(TransformSpec.LENS_LABEL) || TRAKEM2_LENS.equals(leaf.className()) ||
			MPICBG_LENS.equals(leaf.className());
	}

	/**
	 * The transforms without their lens corrections (leaves, and references to specs that are nothing but lens
	 * corrections; a reference to a spec that holds more, e.g. render's [lens, affine] calibrations, becomes the
	 * rest of that spec), for tiles whose pixels have been corrected; null when there was none to remove.
	 */
	public static TransformSpec withoutLensCorrection(final TransformSpec transforms,
		final Map<String, TransformSpec> shared, final Object file, final String where)
	{
		final TransformSpec t = strip(transforms, shared, file, where);
		return t == transforms ? null : t == null ? TransformSpec.list(new ArrayList<>()) : t;
	}

	/** The spec without lens corrections: itself when unchanged, null when nothing is left. */
	private static TransformSpec strip(final TransformSpec s, final Map<String, TransformSpec> shared,
		final Object file, final String where)
	{
		if (s.isList()) {
			final List<TransformSpec> kept = new ArrayList<>();
			boolean changed = false;
			for (final TransformSpec c : s.children()) {
				final TransformSpec k = strip(c, shared, file, where);
				if (k != c) changed = true;
				if (k != null) kept.add(k);
			}
			return !changed ? s : kept.isEmpty() ? null : TransformSpec.list(kept);
		}
		if (s.isRef()) {
			// a shared calibration may hold more than the lens (render's are [lens, affine]): the reference stays
			// when nothing in it is a lens correction, else what is left of it is written in its place
			final TransformSpec target = shared.get(s.refId());
			if (target == null) throw OverlapLensException.inFile(file, where + ": references transform \"" + s.refId() +
				"\", which the file does not define (transformIdToSpecMap)");
			final TransformSpec k = strip(target, shared, file, where);
			return k == target ? s : k;
		}
		return s.isLeaf() && isLensCorrection(s) ? null : s;
	}

	static double[] affine(final TransformSpec leaf, final Object file, final String where) {
		final String[] f = leaf.dataString().trim().split("\\s+");
		final int n = AFFINE.equals(leaf.className()) ? 6 : 2;
		if (f.length != n) throw OverlapLensException.inFile(file, where + ": " + leaf.className() + " needs " + n +
			" numbers in its dataString, has " + (f[0].isEmpty() ? 0 : f.length));
		final double[] v = new double[n];
		for (int i = 0; i < n; i++) {
			try {
				v[i] = Double.parseDouble(f[i]);
			}
			catch (final NumberFormatException e) {
				v[i] = Double.NaN;
			}
			if (!Double.isFinite(v[i])) throw OverlapLensException.inFile(file, where + ": " + leaf.className() +
				" dataString field " + (i + 1) + " is not a finite number: '" + f[i] + "'");
		}
		return n == 6 ? v : new double[] { 1, 0, 0, 1, v[0], v[1] };
	}

	/** The affine "first p, then q". */
	static double[] then(final double[] p, final double[] q) {
		return new double[] { q[0] * p[0] + q[2] * p[1], q[1] * p[0] + q[3] * p[1], q[0] * p[2] + q[2] * p[3],
			q[1] * p[2] + q[3] * p[3], q[0] * p[4] + q[2] * p[5] + q[4], q[1] * p[4] + q[3] * p[5] + q[5] };
	}
}
