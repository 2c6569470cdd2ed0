package org.overlaplens.fit;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * The matches {@code --model auto} and {@code --tile-model auto} choose on when there are many (issue 25 item 2):
 * every candidate is fitted and cross-validated once per spatial fold, so at the report's scale (4 x 12288^2 px
 * tiles, ~156k matches) the choice cost 65 times the division fit. It is made on a deterministic subsample of
 * {@link #LIMIT} matches, stratified so that each tile pair and each block of the camera frame
 * ({@link SpatialFolds}' blocks, by the match's end in its first tile) keeps its share (and at least
 * {@link #MIN_PER_STRATUM} matches, so every pair still places its tiles); the chosen candidate is then fitted on
 * all matches. The candidates' uncertainties over the tile are scaled to all matches (x sqrt(subsample / all),
 * {@link ModelSelection}), so the tile score and the refusals judge the correction that will be written.
 * Within a stratum the matches kept are those of lowest seeded hash: no dependence on the order
 * the matches were found in beyond their index, none on the thread count.
 */
final class MatchSubsample {

	/** Most matches the choice uses: with fewer the subsample is all of them. */
	static int LIMIT = 8000;
	/** Fewest matches a stratum keeps (all of them when it has fewer). */
	static final int MIN_PER_STRATUM = 12;

	private MatchSubsample() {}

	/** The rows of d to choose on, ascending; null when all of them are used. */
	static int[] rows(final IndexedMatches d, final int blocks, final long seed) {
		final int n = d.ta.length;
		if (n <= LIMIT) return null;
		final Map<Long, List<Integer>> strata = new LinkedHashMap<>();
		final int nt = d.ids.size();
		for (int i = 0; i < n; i++) {
			final int lo = Math.min(d.ta[i], d.tb[i]), hi = Math.max(d.ta[i], d.tb[i]);
			final long key = ((long) lo * nt + hi) * blocks * blocks + SpatialFolds.index(d.xa[i], d.ya[i], d.width,
				d.height, blocks);
			strata.computeIfAbsent(key, k -> new ArrayList<>()).add(i);
		}
		final double rate = (double) LIMIT / n;
		final List<Integer> kept = new ArrayList<>();
		for (final List<Integer> s : strata.values()) {
			final int keep = Math.min(s.size(), Math.max(MIN_PER_STRATUM, (int) Math.round(rate * s.size())));
			final Integer[] order = s.toArray(new Integer[0]);
			Arrays.sort(order, (a, b) -> {
				final int c = Long.compare(hash(seed, a), hash(seed, b));
				return c != 0 ? c : Integer.compare(a, b);
			});
			for (int k = 0; k < keep; k++) kept.add(order[k]);
		}
		final int[] r = new int[kept.size()];
		for (int i = 0; i < r.length; i++) r[i] = kept.get(i);
		Arrays.sort(r);
		return r;
	}

	/** A 64-bit mix of the seed and a row (SplitMix64's finaliser): a fixed pseudo-random order of the rows. */
	static long hash(final long seed, final int row) {
		long z = seed * 0x9E3779B97F4A7C15L + row + 0x632BE59BD9B4E019L;
		z = (z ^ (z >>> 30)) * 0xBF58476D1CE4E5B9L;
		z = (z ^ (z >>> 27)) * 0x94D049BB133111EBL;
		return z ^ (z >>> 31);
	}
}
