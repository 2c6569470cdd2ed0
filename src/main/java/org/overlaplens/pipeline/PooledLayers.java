package org.overlaplens.pipeline;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.BiFunction;

import org.overlaplens.fit.LensFit;
import org.overlaplens.fit.Verdict;
import org.overlaplens.match.PointMatch;
import org.overlaplens.util.NumberText;

/**
 * Which layers one camera model is pooled over (estimate --all-layers): all of them first; the layers whose own
 * model then differs from the others' ({@link LensByLayer}: a camera moved, refocused or changed) are left out
 * and the pool is fitted again without them, so they do not pull the pooled model (issue 27: ~3 standard errors
 * in K from one differing layer). Left out they get their own model through {@code apply --per-layer}. When no
 * two layers agree (every layer differs) nothing can be left out: the pooled model then stands for none of them,
 * and its verdict says so instead of "apply".
 * <p>
 * A layer's tiles are those whose id starts with the prefix of its fixed tile's id up to its first '/' (the
 * "Z/oid" ids of the multi-layer run); ids without one cannot be told apart and the pool stays whole.
 */
final class PooledLayers {

	/** The verdict of a pooled model over layers that all differ. */
	static final String PER_LAYER = "per_layer";

	final List<PointMatch> matches;
	final Map<String, int[]> sizes;
	final Map<String, double[]> initial;
	/** The pooled layers' fixed tiles, the first fixing the gauge. */
	final List<String> fixed;
	/** z of the layers left out (empty: none). */
	final List<Double> leftOut = new ArrayList<>();
	/** Every layer differs from the others (nothing could be left out). */
	final boolean allDiffer;

	private PooledLayers(final List<PointMatch> matches, final Map<String, int[]> sizes,
		final Map<String, double[]> initial, final List<String> fixed, final boolean allDiffer)
	{
		this.matches = matches;
		this.sizes = sizes;
		this.initial = initial;
		this.fixed = fixed;
		this.allDiffer = allDiffer;
	}

	/**
	 * @param layerFixed each layer's fixed tile, in the order of {@code z}
	 * @param fit the pooled fit of matches over tile sizes, initial placements and fixed tiles
	 */
	static PooledLayers choose(final List<PointMatch> matches, final Map<String, int[]> sizes,
		final Map<String, double[]> initial, final List<String> layerFixed, final List<Double> z,
		final List<LensFit> layerFits, final BiFunction<List<PointMatch>, TileSet, LensFit> fit)
	{
		final PooledLayers whole = new PooledLayers(matches, sizes, initial, layerFixed, false);
		if (z.size() < 2 || layerFixed.size() != z.size()) return whole;
		final List<String> prefixes = new ArrayList<>();
		for (final String f : layerFixed) {
			final int slash = f.indexOf('/');
			if (slash < 0) return whole;
			prefixes.add(f.substring(0, slash + 1));
		}
		final LensFit all = fit.apply(matches, tiles(sizes, initial, layerFixed));
		final List<Double> differing = LensByLayer.of(all, z, layerFits).differing();
		if (differing.isEmpty()) return whole;
		if (differing.size() == countSameFamily(all, layerFits))
			return new PooledLayers(matches, sizes, initial, layerFixed, true);
		final List<String> out = new ArrayList<>(), keptFixed = new ArrayList<>();
		final List<Double> left = new ArrayList<>();
		for (int i = 0; i < z.size(); i++) {
			if (differing.contains(z.get(i))) {
				out.add(prefixes.get(i));
				left.add(z.get(i));
			}
			else keptFixed.add(layerFixed.get(i));
		}
		if (keptFixed.isEmpty()) return new PooledLayers(matches, sizes, initial, layerFixed, true);
		final List<PointMatch> keptMatches = new ArrayList<>();
		for (final PointMatch m : matches) if (!startsWithAny(m.tileA, out) && !startsWithAny(m.tileB, out))
			keptMatches.add(m);
		final Map<String, int[]> keptSizes = new LinkedHashMap<>();
		for (final Map.Entry<String, int[]> e : sizes.entrySet()) if (!startsWithAny(e.getKey(), out))
			keptSizes.put(e.getKey(), e.getValue());
		final Map<String, double[]> keptInitial = new LinkedHashMap<>();
		for (final Map.Entry<String, double[]> e : initial.entrySet()) if (!startsWithAny(e.getKey(), out))
			keptInitial.put(e.getKey(), e.getValue());
		final PooledLayers p = new PooledLayers(keptMatches, keptSizes, keptInitial, keptFixed, false);
		p.leftOut.addAll(left);
		return p;
	}

	/** Layers whose own model is of the pooled family (the others are never "differing"). */
	private static int countSameFamily(final LensFit pooled, final List<LensFit> layerFits) {
		int n = 0;
		for (final LensFit f : layerFits) if (f.model.type().equals(pooled.model.type())) n++;
		return n;
	}

	static TileSet tiles(final Map<String, int[]> sizes, final Map<String, double[]> initial, final List<String> fixed) {
		return new TileSet(sizes, initial, fixed.get(0), fixed.subList(1, fixed.size()));
	}

	private static boolean startsWithAny(final String id, final List<String> prefixes) {
		for (final String p : prefixes) if (id.startsWith(p)) return true;
		return false;
	}

	/**
	 * What result.json says of the choice: "layers_left_out" (z) with a warning, or for a pool whose layers all
	 * differ a verdict of {@value #PER_LAYER} instead of the fit's own.
	 */
	Map<String, Object> resultEntries(final LensFit pooled, final List<String> warnings) {
		final Map<String, Object> m = new LinkedHashMap<>();
		if (!leftOut.isEmpty()) {
			m.put("layers_left_out", new ArrayList<Object>(leftOut));
			warnings.add("layers z=" + zs(leftOut) + " differ from the others and are left out of the pooled model; " +
				"apply --per-layer corrects them with their own (layer-Z/result.json)");
		}
		if (allDiffer) {
			final Map<String, Object> v = org.overlaplens.fit.PriorVerdict.json(pooled);
			v.put("decision", PER_LAYER);
			final List<Object> reasons = new ArrayList<>();
			reasons.add("every layer's model differs from the others' (lens_by_layer.csv): the pooled model stands for " +
				"none of them");
			v.put("reasons", reasons);
			v.put("next_step", "correct each layer with its own model: apply --per-layer, or apply --model " +
				"layer-Z/result.json per layer");
			m.put("verdict", v);
			warnings.add("every layer differs from the others: the pooled model stands for none of them");
		}
		return m;
	}

	private static String zs(final List<Double> z) {
		final List<String> s = new ArrayList<>();
		for (final double v : z) s.add(NumberText.integerOrShortest(v));
		return String.join(", ", s);
	}
}
