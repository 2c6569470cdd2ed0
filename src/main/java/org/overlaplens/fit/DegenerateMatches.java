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

	/** The matches without exact repeats (first occurrence kept, order kept); notes get one line if any. */
	static List<PointMatch> distinct(final List<PointMatch> matches, final List<String> notes) {
		final Set<List<Object>> seen = new HashSet<>();
		final List<PointMatch> out = new ArrayList<>(matches.size());
		final Map<String, Integer> repeatsPerPair = new LinkedHashMap<>();
		for (final PointMatch m : matches) {
			final boolean swap = m.tileA.compareTo(m.tileB) > 0;
			final List<Object> key = swap ? key(m.tileB, m.xb, m.yb, m.tileA, m.xa, m.ya) : key(m.tileA, m.xa, m.ya,
				m.tileB, m.xb, m.yb);
			if (seen.add(key)) out.add(m);
			else repeatsPerPair.merge(pairLabel(m.tileA, m.tileB), 1, Integer::sum);
		}
		if (!repeatsPerPair.isEmpty()) {
			final List<String> per = new ArrayList<>();
			for (final Map.Entry<String, Integer> e : repeatsPerPair.entrySet()) per.add(e.getKey() + ": " + e
				.getValue());
			notes.add(String.format(Locale.ROOT, "%d of %d matches are exact repeats of another match and were counted " +
				"once (%s): repeated rows are not independent measurements", matches.size() - out.size(), matches.size(),
				String.join(", ", per)));
		}
		return out;
	}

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
