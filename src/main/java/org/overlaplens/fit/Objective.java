package org.overlaplens.fit;

import java.util.Locale;

/** What the fit minimises ({@code --objective}). */
public enum Objective {
	/** Raw-pixel reprojection residuals, every placement but the fixed tile's estimated jointly (LM). */
	REPROJECTION,
	/** The report's mean D, eq. (3), plus the regulariser of eq. (4)-(6); Nelder-Mead, offsets fixed. */
	PAPER;

	/** As spelled on the command line and in result.json. */
	@Override
	public String toString() {
		return name().toLowerCase(Locale.ROOT);
	}
}
