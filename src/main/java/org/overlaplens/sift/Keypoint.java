package org.overlaplens.sift;

/** A refined DoG extremum in its octave's pixels, before orientation and descriptor. */
final class Keypoint {

	/** Integer pixel and level the refinement converged at. */
	final int px, py, layer;
	/**
	 * Sub-pixel position (octave pixels; for a chunk of the first octave, in the whole octave's pixels, while px,
	 * py index the chunk's arrays) and blur (octave pixels).
	 */
	final double x, y, sigma;

	Keypoint(final int px, final int py, final int layer, final double x, final double y, final double sigma) {
		this.px = px;
		this.py = py;
		this.layer = layer;
		this.x = x;
		this.y = y;
		this.sigma = sigma;
	}
}
