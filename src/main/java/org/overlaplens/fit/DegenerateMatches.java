package org.overlaplens.fit;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;

import org.overlaplens.OverlapLensException;
import org.overlaplens.match.PointMatch;

/**
 * Matches that carry no more information than fewer of them would. Repeated rows (the same correspondence
 * twice, also with A and B swapped) would count as independent measurements and shrink every standard
 * error by sqrt(copies); they are kept once. A pair whose matches all have the same displacement to the
 * last bit shows bit-identical pixels in its overlap (one image referenced by two patches, or a copied
 * file): no two exposures of a camera agree that well (shot noise alone moves SIFT's sub-pixel positions
 * by hundredths of a pixel), and its zero residuals would make the robust scale reject every real match.
 * Such a pair is refused, naming its tiles.
 */
final class DegenerateMatches {

	private DegenerateMatches() {}

	/** Fewest distinct matches of a pair for "all displacements identical" to mean identical pixels. */
	static final int MIN_IDENTICAL = 3;

	/**
	 * Two matches of one pair closer than this (px, in each of the four coordinates, either orientation) are one
	 * measurement: shot noise alone moves SIFT's sub-pixel positions by hundredths of a pixel, so independent
	 * exposures never agree this well, while a copied row with rounding or a generator's jitter does (the hunt: 12
	 * matches 100 times each with 1e-7 px jitter passed as 1200, "no_distortion" at a third of the true error).
	 */
	static final double NEAR_DUPLICATE_PX = 0.01;

	/**
	 * The matches without repeats, exact or within {@link #NEAR_DUPLICATE_PX} (first occurrence kept, order
	 * kept); notes get one line if any.
	 */
	static List<PointMatch> distinct(final List<PointMatch> matches, final List<String> notes) {
		final Map<List<Object>, List<double[]>> cells = new java.util.HashMap<>();
		final List<PointMatch> out = new ArrayList<>(matches.size());
		final Map<String, Integer> repeatsPerPair = new LinkedHashMap<>();
		final double t = NEAR_DUPLICATE_PX;
		for (final PointMatch m : matches) {
			final boolean swap = m.tileA.compareTo(m.tileB) > 0;
			final String a = swap ? m.tileB : m.tileA, b = swap ? m.tileA : m.tileB;
			final double[] p = swap ? new double[] { m.xb, m.yb, m.xa, m.ya } : new double[] { m.xa, m.ya, m.xb, m.yb };
			final long cx = (long) Math.floor(p[0] / t), cy = (long) Math.floor(p[1] / t);
			boolean repeat = false;
			for (long dy = -1; dy <= 1 && !repeat; dy++) for (long dx = -1; dx <= 1 && !repeat; dx++) {
				final List<double[]> c = cells.get(java.util.Arrays.<Object> asList(a, b, cx + dx, cy + dy));
				if (c != null) for (final double[] q : c)
					if (Math.abs(q[0] - p[0]) <= t && Math.abs(q[1] - p[1]) <= t && Math.abs(q[2] - p[2]) <= t && Math.abs(
						q[3] - p[3]) <= t) repeat = true;
			}
			if (!repeat) {
				cells.computeIfAbsent(java.util.Arrays.<Object> asList(a, b, cx, cy), k -> new ArrayList<>()).add(p);
				out.add(m);
			}
			else repeatsPerPair.merge(pairLabel(m.tileA, m.tileB), 1, Integer::sum);
		}
		if (!repeatsPerPair.isEmpty()) {
			final List<String> per = new ArrayList<>();
			for (final Map.Entry<String, Integer> e : repeatsPerPair.entrySet()) per.add(e.getKey() + ": " + e
				.getValue());
			notes.add(String.format(Locale.ROOT, "%d of %d matches are %s of another match and were counted " +
				"once (%s): repeated rows are not independent measurements", matches.size() - out.size(), matches.size(),
				REPEATS, String.join(", ", per)));
		}
		return out;
	}

	/** What a repeat is, in every message that counts them. */
	static final String REPEATS = "exact repeats (or within " + NEAR_DUPLICATE_PX + " px)";

	/**
	 * Refuses a pair with at least {@link #MIN_IDENTICAL} distinct matches that all share one displacement
	 * (x_b - x_a, y_b - y_a) bit for bit.
	 */
	static void refuseIdenticalPairs(final List<PointMatch> matches) {
		final Map<String, double[]> first = new LinkedHashMap<>();
		final Map<String, Integer> count = new LinkedHashMap<>();
		final Set<String> differs = new HashSet<>();
		for (final PointMatch m : matches) {
			final boolean swap = m.tileA.compareTo(m.tileB) > 0;
			final String pair = pairLabel(m.tileA, m.tileB);
			final double dx = swap ? m.xa - m.xb : m.xb - m.xa, dy = swap ? m.ya - m.yb : m.yb - m.ya;
			final double[] d = first.get(pair);
			if (d == null) first.put(pair, new double[] { dx, dy });
			else if (Double.doubleToLongBits(d[0]) != Double.doubleToLongBits(dx) || Double.doubleToLongBits(
				d[1]) != Double.doubleToLongBits(dy)) differs.add(pair);
			count.merge(pair, 1, Integer::sum);
		}
		for (final Map.Entry<String, Integer> e : count.entrySet()) {
			if (e.getValue() < MIN_IDENTICAL || differs.contains(e.getKey())) continue;
			final double[] d = first.get(e.getKey());
			throw new OverlapLensException(String.format(Locale.ROOT, "tiles %s show bit-identical pixels: all %d of " +
				"their matches have the same displacement (%s, %s) px to the last bit, which no two exposures do; is " +
				"one image referenced by two patches, or a file copied? Remove one of the two", e.getKey(), e.getValue(),
				d[0], d[1]));
		}
	}

	private static String pairLabel(final String a, final String b) {
		return a.compareTo(b) <= 0 ? "'" + a + "' and '" + b + "'" : "'" + b + "' and '" + a + "'";
	}

	private static List<Object> key(final String a, final double xa, final double ya, final String b,
		final double xb, final double yb)
	{
		final List<Object> k = new ArrayList<>(6);
		k.add(a);
		k.add(Double.doubleToLongBits(xa));
		k.add(Double.doubleToLongBits(ya));
		k.add(b);
		k.add(Double.doubleToLongBits(xb));
		k.add(Double.doubleToLongBits(yb));
		return k;
	}
}
