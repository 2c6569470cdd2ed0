package org.overlaplens.pipeline;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;

import org.overlaplens.match.OffsetSolver;
import org.overlaplens.match.Overlap;
import org.overlaplens.match.PointMatch;
import org.overlaplens.match.TranslationEstimate;
import org.overlaplens.trakem2.TrakEM2Patch;

/**
 * What the offset pre-estimate could not settle, and tiles the fit did without, as warnings (stderr and
 * result.json): a periodic specimen (several comparable histogram peaks), a pair that disagrees with its
 * loop, a tile with no matches. Nothing is left out silently.
 */
final class OffsetWarnings {

	private OffsetWarnings() {}

	static List<String> of(final OffsetSolver.Solution s, final List<Overlap> overlaps,
		final List<TrakEM2Patch> patches)
	{
		final List<String> w = new ArrayList<>();
		for (int k = 0; k < overlaps.size(); k++) {
			final TranslationEstimate e = s.estimates.get(k);
			if (!e.isAmbiguous()) continue;
			final String how = s.switched.contains(k) ? "took the one the other pairs around its loop agree with"
				: "took the one nearest the project's offset";
			w.add(String.format(Locale.ROOT, "pair %s: the offset histogram has %d comparable peaks (a periodic " +
				"specimen such as a calibration grating?); %s, a correction of (%+.1f, %+.1f) px; the others are at %s. " +
				"If the project's offsets are off by half a period or more, this pair is placed a period off", name(k,
					overlaps, patches), e.alternatives.size() + 1, how, e.dx, e.dy, e.describeAlternatives()));
		}
		for (final int k : s.inconsistent) {
			final TranslationEstimate e = s.estimates.get(k);
			final int a = overlaps.get(k).index(0), b = overlaps.get(k).index(1);
			final double rx = s.shift[b][0] - s.shift[a][0] - e.dx, ry = s.shift[b][1] - s.shift[a][1] - e.dy;
			w.add(String.format(Locale.ROOT, "pair %s: its offset correction (%+.1f, %+.1f) px disagrees with the " +
				"layer's by %.1f px (more than %.0f): %s", name(k, overlaps, patches), e.dx, e.dy, Math.hypot(rx, ry),
				OffsetSolver.LOOP_TOLERANCE, s.unresolved.contains(k) ? "the pairs around its loop each have one clear peak, so " +
					"a strong lens distortion (which the fit estimates with the offsets) or a small overlap is the likely " +
					"cause; if the residuals stay high, check the project's offsets of these tiles" :
					"the other pairs around its loops agree without it, so it was left out of the offsets (a period of " +
					"the specimen off?)"));
		}
		return w;
	}

	/**
	 * The refusal when loops of the tile graph do not close, no single pair explains it and one of those pairs'
	 * offset histograms has comparable peaks: an ambiguity (a periodic specimen) the offsets cannot be resolved by;
	 * null when there is none. Loops whose pairs each have one clear peak are no ambiguity: a strong lens makes
	 * the translations of a loop's overlaps differ by its distortion (a 2x2 of 1280 px tiles with K = 2e-8, about
	 * 15 px at the corners: the diagonal pairs disagree by 8.7 px), and the fit estimates the offsets with the lens;
	 * {@link #of} warns about them.
	 */
	static String unresolved(final OffsetSolver.Solution s, final List<Overlap> overlaps,
		final List<TrakEM2Patch> patches)
	{
		boolean periodic = false;
		for (final int k : s.unresolved) periodic |= s.estimates.get(k).isAmbiguous();
		if (!periodic) return null;
		final List<String> pairs = new ArrayList<>();
		double worst = 0;
		for (final int k : s.unresolved) {
			final TranslationEstimate e = s.estimates.get(k);
			final int a = overlaps.get(k).index(0), b = overlaps.get(k).index(1);
			worst = Math.max(worst, Math.hypot(s.shift[b][0] - s.shift[a][0] - e.dx, s.shift[b][1] - s.shift[a][1] - e.dy));
			pairs.add(name(k, overlaps, patches));
		}
		return String.format(Locale.ROOT, "the offsets are ambiguous: the corrections of pairs %s disagree around " +
			"their loops by up to %.1f px (more than %.0f) and no one pair explains it (a periodic specimen whose " +
			"period the offset histogram cannot tell apart?); correct the project's offsets of these tiles to within " +
			"half a period, or leave one of them out (--tiles)", String.join(", ", pairs), worst,
			OffsetSolver.LOOP_TOLERANCE);
	}

	/**
	 * Tiles the fit did not use (no match with any tile): named, with their pairs' match counts. They still
	 * get the correction in corrected.xml: every tile of the montage comes from the same camera.
	 */
	static List<String> leftOut(final List<String> fitted, final List<TrakEM2Patch> patches,
		final List<Overlap> overlaps, final List<List<PointMatch>> pairs)
	{
		final Set<String> in = new LinkedHashSet<>(fitted);
		final List<String> w = new ArrayList<>();
		for (int i = 0; i < patches.size(); i++) {
			final TrakEM2Patch p = patches.get(i);
			if (in.contains(p.oid)) continue;
			final List<String> counts = new ArrayList<>();
			for (int k = 0; k < overlaps.size(); k++)
				if (overlaps.get(k).involves(i)) counts.add("with " + TileName.of(patches.get(overlaps.get(k).index(0) == i ?
					overlaps.get(k).index(1) : overlaps.get(k).index(0))) + ": " + pairs.get(k).size());
			w.add(String.format(Locale.ROOT, "tile %s is left out of the fit: none of its overlaps has matches " +
				"(%s); its offset may be wrong by more than the matching window (a period of a periodic specimen?). " +
				"corrected.xml still gives it the correction, as all tiles come from one camera", TileName.of(p), String
					.join(", ", counts)));
		}
		return w;
	}

	private static String name(final int k, final List<Overlap> overlaps, final List<TrakEM2Patch> patches) {
		return TileName.pair(overlaps.get(k), patches);
	}
}
