package org.overlaplens.match;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Locale;

/**
 * The correction {@link TranslationEstimator} found for one pair: move tile B by (dx, dy) in world
 * coordinates ({@code tileB.shifted(dx, dy)}) so that its features land on A's. votes counts the
 * features of A that found a descriptor partner within the tolerance, support those that agree with
 * the mode (within the refinement radius).
 */
public final class TranslationEstimate {

	public final double dx, dy;
	public final int votes, support;
	/** Standard deviation of the supporting displacements (px, both axes pooled). */
	public final double spread;

	/**
	 * Other peaks of the vote histogram about as strong as the chosen one ({dx, dy, support} each; empty
	 * when the mode was clear): a periodic specimen, where the histogram alone cannot say which is right.
	 */
	public final List<double[]> alternatives;

	public TranslationEstimate(final double dx, final double dy, final int votes, final int support,
		final double spread)
	{
		this(dx, dy, votes, support, spread, Collections.<double[]> emptyList());
	}

	public TranslationEstimate(final double dx, final double dy, final int votes, final int support,
		final double spread, final List<double[]> alternatives)
	{
		this.dx = dx;
		this.dy = dy;
		this.votes = votes;
		this.support = support;
		this.spread = spread;
		this.alternatives = Collections.unmodifiableList(new ArrayList<>(alternatives));
	}

	/** Several comparable histogram peaks: the correction nearest the project's offset was taken. */
	public boolean isAmbiguous() {
		return !alternatives.isEmpty();
	}

	/** The same estimate with another of its peaks chosen (the chosen one becomes an alternative). */
	public TranslationEstimate choosing(final int alternative) {
		final double[] c = alternatives.get(alternative);
		final List<double[]> rest = new ArrayList<>();
		rest.add(new double[] { dx, dy, support });
		for (int k = 0; k < alternatives.size(); k++) if (k != alternative) rest.add(alternatives.get(k));
		return new TranslationEstimate(c[0], c[1], votes, (int) c[2], spread, rest);
	}

	/** The alternatives as "(dx, dy)" in px, for a warning. */
	public String describeAlternatives() {
		final StringBuilder sb = new StringBuilder();
		for (final double[] c : alternatives) {
			if (sb.length() > 0) sb.append(", ");
			sb.append(String.format(Locale.ROOT, "(%+.1f, %+.1f)", c[0], c[1]));
		}
		return sb.toString();
	}

	/** Enough agreeing votes to trust the mode: at least minSupport and a fifth of all votes. */
	public boolean isReliable(final int minSupport) {
		return support >= minSupport && support * 5 >= votes;
	}

	public double magnitude() {
		return Math.hypot(dx, dy);
	}

	@Override
	public String toString() {
		return String.format(Locale.ROOT, "correction (%.2f, %.2f) px from %d of %d votes, spread %.2f px",
			dx, dy, support, votes, spread) + (isAmbiguous() ? "; comparable peaks at " + describeAlternatives() : "");
	}
}
