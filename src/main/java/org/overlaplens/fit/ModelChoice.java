package org.overlaplens.fit;

import java.util.Locale;

import org.overlaplens.model.LensFamily;

/**
 * What {@code --model} asks for: one lens family, smooth (the polynomial with a bending-energy penalty,
 * {@link SmoothField}), or auto (chosen by spatial cross-validation, {@link ModelSelection}).
 */
public enum ModelChoice {
	DIVISION(LensFamily.DIVISION), DIVISION2(LensFamily.DIVISION2), BROWN(LensFamily.BROWN),
	POLYNOMIAL(LensFamily.POLYNOMIAL), SMOOTH(LensFamily.POLYNOMIAL), AUTO(null);

	private final LensFamily family;

	ModelChoice(final LensFamily family) {
		this.family = family;
	}

	/** The family to fit (smooth: the polynomial); null for {@link #AUTO}, which tries every candidate. */
	public LensFamily family() {
		return family;
	}

	/** As spelled on the command line and in result.json (a family's own name, smooth, auto). */
	@Override
	public String toString() {
		return name().toLowerCase(Locale.ROOT);
	}
}
