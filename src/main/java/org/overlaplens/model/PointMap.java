package org.overlaplens.model;

/** A map of the plane, e.g. a lens correction from distorted (raw) pixels to corrected ones. */
public interface PointMap {

	/** Writes the image of (x, y) into out[0], out[1]. */
	void apply(double x, double y, double[] out);
}
