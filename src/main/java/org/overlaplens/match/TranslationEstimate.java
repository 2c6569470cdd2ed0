package org.overlaplens.match;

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

	public TranslationEstimate(final double dx, final double dy, final int votes, final int support,
		final double spread)
	{
		this.dx = dx;
		this.dy = dy;
		this.votes = votes;
		this.support = support;
		this.spread = spread;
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
		return String.format(java.util.Locale.ROOT, "correction (%.2f, %.2f) px from %d of %d votes, spread %.2f px",
			dx, dy, support, votes, spread);
	}
}
