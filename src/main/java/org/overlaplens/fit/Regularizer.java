package org.overlaplens.fit;

import java.util.Locale;

/** The report's regulariser R^sigma on the centre's distance from the tile middle, eq. (4)-(6) ({@code --regularizer}). */
public enum Regularizer {
	NONE(0), R1(1), R2(2), R4(4);

	/** The exponent sigma of eq. (4)-(6); 0: no regulariser. */
	public final int sigma;

	Regularizer(final int sigma) {
		this.sigma = sigma;
	}

	/** As spelled on the command line and in result.json. */
	@Override
	public String toString() {
		return name().toLowerCase(Locale.ROOT);
	}
}
