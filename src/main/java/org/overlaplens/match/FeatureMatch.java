package org.overlaplens.match;

/** A matched pair of features by index: feature indexA of the fixed tile, indexB of the other. */
public final class FeatureMatch {

	public final int indexA, indexB;
	/** Squared descriptor distance, OpenCV units squared. */
	public final int distanceSquared;

	public FeatureMatch(final int indexA, final int indexB, final int distanceSquared) {
		this.indexA = indexA;
		this.indexB = indexB;
		this.distanceSquared = distanceSquared;
	}

	@Override
	public String toString() {
		return indexA + "~" + indexB + " (" + Math.sqrt(distanceSquared) + ")";
	}
}
