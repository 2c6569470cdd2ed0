package org.overlaplens.report;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.overlaplens.fit.ResidualStats;
import org.overlaplens.match.PointMatch;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.util.NumberText;

/**
 * report.html's residuals per tile and per pair: each match's montage disagreement before and after the
 * correction, a tile or pair that stands out highlighted, long tables sorted worst first and folded.
 */
final class ResidualTables {

	private ResidualTables() {}

	/**
	 * Per tile and per pair: the matches' montage disagreement before and after (median, p95), the rows whose
	 * after-median is more than twice the whole layer's highlighted, so a bad tile stands out.
	 */
	static void residualTables(final HtmlReport r, final EstimateRun run, final EstimateFigures figures)
	{
		final List<PointMatch> m = figures.matches;
		if (m == null || m.isEmpty()) return;
		final List<TrakEM2Patch> patches = run.patches;
		final Map<String, String> names = new LinkedHashMap<>();
		for (int i = 0; i < patches.size(); i++) names.put(patches.get(i).oid, run.tileNames.get(i));
		final Map<String, List<Integer>> byTile = new LinkedHashMap<>(), byPair = new LinkedHashMap<>();
		for (final TrakEM2Patch p : patches) byTile.put(p.oid, new ArrayList<>());
		for (int i = 0; i < m.size(); i++) {
			final PointMatch q = m.get(i);
			byTile.computeIfAbsent(q.tileA, k -> new ArrayList<>()).add(i);
			byTile.computeIfAbsent(q.tileB, k -> new ArrayList<>()).add(i);
			byPair.computeIfAbsent(q.tileA + "\t" + q.tileB, k -> new ArrayList<>()).add(i);
		}
		final double all = new ResidualStats(figures.after).median;
		r.subsection("Residuals per tile and per pair");
		r.paragraph(String.format(Locale.ROOT, "Each match's disagreement in the montage (px), all matches (outliers " +
			"included), before the correction (offsets only) and after it. Highlighted: an after-median above twice the " +
			"layer's (%.3f px), a tile or pair to look at.", all));
		final java.util.Set<Integer> highTiles = new java.util.HashSet<>(), highPairs = new java.util.HashSet<>();
		final List<List<String>> t = new ArrayList<>();
		for (final Map.Entry<String, List<Integer>> e : byTile.entrySet()) {
			if (residualRow(t, names.getOrDefault(e.getKey(), e.getKey()), e.getValue(), figures, all))
				highTiles.add(t.size() - 1);
		}
		worstFirst(t, highTiles);
		final List<String> head = Arrays.asList("", "matches", "before median", "before p95", "after median",
			"after p95");
		final List<String> tileHead = new ArrayList<>(head);
		tileHead.set(0, "tile");
		r.table(tileHead, t, highTiles, FOLD_ROWS, (t.size() - FOLD_ROWS) + " more tiles, by after median");
		final List<List<String>> p = new ArrayList<>();
		for (final Map.Entry<String, List<Integer>> e : byPair.entrySet()) {
			final String[] ab = e.getKey().split("\t");
			if (residualRow(p, names.getOrDefault(ab[0], ab[0]) + " - " + names.getOrDefault(ab[1], ab[1]), e.getValue(),
				figures, all)) highPairs.add(p.size() - 1);
		}
		worstFirst(p, highPairs);
		final List<String> pairHead = new ArrayList<>(head);
		pairHead.set(0, "pair");
		r.table(pairHead, p, highPairs, FOLD_ROWS, (p.size() - FOLD_ROWS) + " more pairs, by after median");
	}

	/** Rows of a per-tile or per-pair table shown open; past this many, sorted worst first and the rest folded. */
	static final int FOLD_ROWS = 20;

	/**
	 * A table longer than {@link #FOLD_ROWS}: its rows sorted by after median (column 4), worst first (ties and
	 * tiles without matches in their order), the highlighted indices following their rows. Shorter ones keep the
	 * project's order.
	 */
	static void worstFirst(final List<List<String>> rows, final java.util.Set<Integer> high) {
		if (rows.size() <= FOLD_ROWS) return;
		final List<Integer> order = new ArrayList<>();
		for (int i = 0; i < rows.size(); i++) order.add(i);
		final java.util.function.ToDoubleFunction<Integer> key = i -> {
			try {
				final double v = Double.parseDouble(rows.get(i).get(4));
				return Double.isNaN(v) ? Double.NEGATIVE_INFINITY : v;
			}
			catch (final NumberFormatException e) {
				return Double.NEGATIVE_INFINITY;
			}
		};
		order.sort((a, b) -> Double.compare(key.applyAsDouble(b), key.applyAsDouble(a)));
		final List<List<String>> sorted = new ArrayList<>();
		final java.util.Set<Integer> moved = new java.util.HashSet<>();
		for (int k = 0; k < order.size(); k++) {
			sorted.add(rows.get(order.get(k)));
			if (high.contains(order.get(k))) moved.add(k);
		}
		rows.clear();
		rows.addAll(sorted);
		high.clear();
		high.addAll(moved);
	}

	/** Adds the row; true when its after-median stands out (twice the layer's). */
	private static boolean residualRow(final List<List<String>> rows, final String name, final List<Integer> idx,
		final EstimateFigures figures, final double all)
	{
		final double[] b = new double[idx.size()], a = new double[idx.size()];
		for (int i = 0; i < b.length; i++) {
			b[i] = figures.before[idx.get(i)];
			a[i] = figures.after[idx.get(i)];
		}
		final ResidualStats sb = new ResidualStats(b), sa = new ResidualStats(a);
		rows.add(Arrays.asList(name, Integer.toString(b.length), f3(sb.median), f3(sb.p95), f3(sa.median), f3(sa.p95)));
		return b.length > 0 && sa.median > 2 * all;
	}

	private static String f3(final double v) {
		return NumberText.fixed(v, 3);
	}
}
