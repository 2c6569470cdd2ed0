package org.overlaplens.pipeline;

import java.util.ArrayList;
import java.util.Collection;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.overlaplens.OverlapLensException;
import org.overlaplens.fit.FitOptions;
import org.overlaplens.fit.LensEstimator;
import org.overlaplens.fit.LensFit;
import org.overlaplens.fit.MeanDistanceObjective;
import org.overlaplens.fit.SweepObjective;
import org.overlaplens.match.PointMatch;
import org.overlaplens.match.TileGeometry;

/**
 * The tiles one fit places, as mpicbg's TileConfiguration holds them: ids in order, their sizes, their
 * initial placement and the fixed tiles whose placements fix the gauge - the first, and one more per montage
 * that no match links to the others (pooled layers). The placement is each tile's affine where it came from a
 * project (estimate: {@link #placed}) and, for the fit, the montage position of each tile's origin. Estimate
 * (per layer), fit and the pooled fit build one and hand it to the fit, whose own API takes the same facts as
 * maps.
 */
public final class TileSet {

	private final Map<String, int[]> sizes;
	private final Map<String, double[]> offsets;
	private final String fixed;
	private final List<String> alsoFixed;
	/** Each tile's placement as an affine, in tile order (translations where only offsets were given). */
	private final List<TileGeometry> geometry;

	/**
	 * @param sizes {w, h} per tile id, in tile order (may list tiles that have no offset: they get no matches)
	 * @param offsets initial montage position of each tile's origin
	 * @param fixed the tile whose placement fixes the gauge
	 * @param alsoFixed one fixed tile per further montage that no match links to the first
	 */
	public TileSet(final Map<String, int[]> sizes, final Map<String, double[]> offsets, final String fixed,
		final Collection<String> alsoFixed)
	{
		this.sizes = Collections.unmodifiableMap(new LinkedHashMap<>(sizes));
		this.offsets = Collections.unmodifiableMap(new LinkedHashMap<>(offsets));
		this.fixed = fixed;
		this.alsoFixed = Collections.unmodifiableList(new ArrayList<>(alsoFixed));
		final List<TileGeometry> g = new ArrayList<>();
		for (final Map.Entry<String, int[]> e : this.sizes.entrySet()) {
			final double[] o = this.offsets.get(e.getKey());
			if (o != null) g.add(TileGeometry.translated(e.getKey(), e.getValue()[0], e.getValue()[1], o[0], o[1]));
		}
		this.geometry = Collections.unmodifiableList(g);
	}

	private TileSet(final Map<String, int[]> sizes, final Map<String, double[]> offsets,
		final List<TileGeometry> geometry)
	{
		this.sizes = Collections.unmodifiableMap(sizes);
		this.offsets = Collections.unmodifiableMap(offsets);
		this.fixed = geometry.get(0).id;
		this.alsoFixed = Collections.emptyList();
		this.geometry = Collections.unmodifiableList(new ArrayList<>(geometry));
	}

	public TileSet(final Map<String, int[]> sizes, final Map<String, double[]> offsets, final String fixed) {
		this(sizes, offsets, fixed, Collections.<String> emptyList());
	}

	/**
	 * The tiles of one layer placed by their affines (a patch's, in the project), the first fixed. Their fit
	 * offsets are in the fixed tile's pixel axes, anchored at its world origin: world offsets for unrotated
	 * tiles, and still right when the whole layer is rotated or scaled (the fit places tiles by offsets).
	 */
	public static TileSet placed(final List<TileGeometry> placed) {
		final Map<String, int[]> sizes = new LinkedHashMap<>();
		final Map<String, double[]> offsets = new LinkedHashMap<>();
		final TileGeometry fixedTile = placed.get(0);
		final double[] local = new double[2];
		for (final TileGeometry t : placed) {
			sizes.put(t.id, new int[] { (int) t.width, (int) t.height });
			fixedTile.toLocal(t.offsetX(), t.offsetY(), local);
			offsets.put(t.id, new double[] { fixedTile.offsetX() + local[0], fixedTile.offsetY() + local[1] });
		}
		return new TileSet(sizes, offsets, placed);
	}

	/** The same tiles moved by {@code shift[i]} (world px) each, e.g. by the offset pre-estimate. */
	public TileSet shifted(final double[][] shift) {
		final List<TileGeometry> moved = new ArrayList<>();
		for (int i = 0; i < geometry.size(); i++) moved.add(geometry.get(i).shifted(shift[i][0], shift[i][1]));
		return placed(moved);
	}

	/** Each tile's placement as an affine, in tile order (tiles without an offset left out). */
	public List<TileGeometry> geometry() {
		return geometry;
	}

	public int count() {
		return geometry.size();
	}

	/** Tile ids in order. */
	public List<String> ids() {
		return new ArrayList<>(sizes.keySet());
	}

	/** {w, h} per tile id. */
	public Map<String, int[]> sizes() {
		return sizes;
	}

	/** Initial montage position of each tile's origin. */
	public Map<String, double[]> offsets() {
		return offsets;
	}

	public String fixed() {
		return fixed;
	}

	public List<String> alsoFixed() {
		return alsoFixed;
	}

	/** {w, h} of the fixed tile (one camera: every tile's). */
	public int[] tileSize() {
		return sizes.get(fixed);
	}

	/**
	 * The joint fit of the lens model and the placements to the matches (see
	 * {@link LensEstimator#estimate(List, Map, Map, String, Collection, FitOptions)}).
	 *
	 * @throws OverlapLensException with the fit's kind: a bad option, too few matches, no convergence
	 */
	public LensFit fit(final List<PointMatch> matches, final FitOptions options) {
		return LensEstimator.estimate(matches, sizes, offsets, fixed, alsoFixed, options);
	}

	/** The report's objective at these placements, for the offset sweep. */
	public MeanDistanceObjective sweepObjective(final List<PointMatch> matches, final FitOptions options) {
		return SweepObjective.of(matches, sizes, offsets, fixed, options);
	}
}
