package org.overlaplens.sift;

import java.util.Locale;

/**
 * Whose SIFT finds the features ({@code --features}): the plugin's own ({@link Sift}, the default) or mpicbg's
 * {@code FloatArray2DSIFT}, which Fiji ships ({@link MpicbgSift}). Matching, fit and verdict are the same after
 * either.
 */
public enum FeatureSource {
	OVERLAPLENS, MPICBG;

	/** As spelled on the command line, in the Fiji dialog and in result.json. */
	@Override
	public String toString() {
		return name().toLowerCase(Locale.ROOT);
	}
}
