package org.overlaplens.pipeline;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.overlaplens.fit.LensFit;
import org.overlaplens.fit.MatchResiduals;
import org.overlaplens.match.PointMatch;
import org.overlaplens.match.TileGeometry;
import org.overlaplens.model.Affine2D;
import org.overlaplens.model.AffineFreeCorrection;
import org.overlaplens.model.PointMap;
import org.overlaplens.util.Json;

/**
 * The fitted tile placements as TrakEM2 patch affines for the affine-free correction C' written into the
 * tiles ({@link AffineFreeCorrection}): per tile, world = M o C'(raw pixel), with P the
 * fit's placement (translation, rigid, similarity or affine; g = A (u - m) + m + t) and W the map from the fit's
 * montage frame (the fixed tile's pixel axes, anchored at its world origin: {@link TileSet#placed}) to the layer.
 * Written relative to the fixed tile, M = AT_fixed o G^-1 o P_fixed^-1 o P o G: the fixed tile keeps its project
 * placement, the others move by what the fit found.
 */
final class CorrectedPlacements {

	private CorrectedPlacements() {}

	/**
	 * @param fixedTile the fixed tile as the project placed it: the anchor of the montage
	 * @return patch oid -> affine after C', {@link Affine2D} order, for every tile the fit placed
	 */
	static Map<String, double[]> of(final LensFit fit, final AffineFreeCorrection c, final TileGeometry fixedTile) {
		final double mx = 0.5 * fit.model.width, my = 0.5 * fit.model.height, r = 0.5 * fit.model.width;
		final double[] fixedInverse = Affine2D.invert(fit.tileModel.affine(fit.placements.get(fit.fixedTile), 0, mx, my,
			r));
		final double[] anchor = fixedTile.affine();
		final Map<String, double[]> out = new LinkedHashMap<>();
		for (final String id : fit.tiles) {
			final double[] q = fit.placements.get(id);
			if (q == null) continue;
			out.put(id, c.placement(anchor, Affine2D.compose(fixedInverse, fit.tileModel.affine(q, 0, mx, my, r))));
		}
		return out;
	}

	/**
	 * How far apart the inlier matches land in the layer when each tile's raw pixels go through {@code ct} and
	 * then its affine: the rms over the inliers whose two tiles both have one of the length of
	 * M_a(ct(a)) - M_b(ct(b)), px (NaN when there is none). With the written correction and placements this is
	 * what a user sees in corrected.xml; with the identity and the project's affines, the raw project's.
	 */
	static double disagreement(final List<PointMatch> matches, final MatchResiduals fit, final PointMap ct,
		final Map<String, double[]> affines)
	{
		final double[] a = new double[2], b = new double[2];
		double s = 0;
		int n = 0;
		for (final PointMatch m : matches) {
			final double[] ma = affines.get(m.tileA), mb = affines.get(m.tileB);
			if (ma == null || mb == null || !fit.inlier(m)) continue;
			ct.apply(m.xa, m.ya, a);
			Affine2D.apply(ma, a[0], a[1], a);
			ct.apply(m.xb, m.yb, b);
			Affine2D.apply(mb, b[0], b[1], b);
			s += (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]);
			n++;
		}
		return n == 0 ? Double.NaN : Math.sqrt(s / n);
	}

	/** result.json's "corrected_placements": what corrected.xml's patches hold after the correction. */
	static Map<String, Object> toJson(final Map<String, double[]> placements, final boolean written) {
		final Map<String, Object> m = new LinkedHashMap<>();
		m.put("written", written);
		m.put("form", "per tile oid the patch affine after the written correction C' (TrakEM2 transform without its " +
			"bounding-box origin), [a, b, c, d, e, f]: x' = a x + c y + e, y' = b x + d y + f");
		final Map<String, Object> t = new LinkedHashMap<>();
		for (final Map.Entry<String, double[]> e : placements.entrySet()) t.put(e.getKey(), Json.list(e.getValue()));
		m.put("tiles", t);
		return m;
	}

	/** result.json's "correction_affine_removed": G, taken out of the fitted correction before writing it. */
	static Map<String, Object> removedJson(final AffineFreeCorrection c) {
		final Map<String, Object> m = new LinkedHashMap<>();
		m.put("matrix", Json.list(c.removed()));
		m.put("area_scale", c.areaScale());
		m.put("rotation_deg", c.rotationDegrees());
		m.put("definition", "G, the least-squares affine of the fitted correction's displacement over the tile (41 x 41 " +
			"grid), [a, b, c, d, e, f]: x' = a x + c y + e, y' = b x + d y + f; the written correction is G^-1 o model, " +
			"the placements carry G");
		return m;
	}
}
