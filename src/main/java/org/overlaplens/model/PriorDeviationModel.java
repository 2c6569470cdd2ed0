package org.overlaplens.model;

import java.util.Map;

/**
 * The prior's correction updated by a deviation ({@code --prior}, issue 30): the polynomial P0 of the prior
 * ({@link LensPrior#onTile}) plus a deviation D of the same degree, U(x) = P0(x) + D(x) - x + x, i.e. the
 * coefficients c0 + d. The parameters are the deviation's d alone, so a penalty d^T (lambda B) d on them (the
 * fit's ridge toward the prior) is a penalty toward the prior, and d = 0 is the prior unchanged. Additive rather than
 * composed: for deviations of a few pixels, P0(x + D(x)) and P0(x) + D(x) differ by |grad P0 - I| |D|, a few
 * thousandths of a pixel for a lens field; and the sum stays one polynomial, so what is written
 * ({@link #toJson()}, {@link #reportValues()}: the updated coefficients, type "polynomial") is read back by apply
 * and TrakEM2 as any polynomial correction.
 */
public final class PriorDeviationModel extends LensModel {

	private final PolynomialModel prior, updated;

	public PriorDeviationModel(final PolynomialModel prior, final double[] deviation) {
		super(prior.width, prior.height, deviation);
		if (deviation.length != prior.parameterCount()) throw new IllegalArgumentException("expected " + prior
			.parameterCount() + " deviation parameters");
		this.prior = prior;
		final double[] c = prior.parameters();
		for (int i = 0; i < c.length; i++) c[i] += deviation[i];
		this.updated = new PolynomialModel(prior.width, prior.height, prior.degree(), c);
	}

	/** The prior unchanged (zero deviation). */
	public static PriorDeviationModel at(final PolynomialModel prior) {
		return new PriorDeviationModel(prior, new double[prior.parameterCount()]);
	}

	public PolynomialModel prior() {
		return prior;
	}

	/** The updated correction, prior plus deviation. */
	public PolynomialModel updated() {
		return updated;
	}

	/** The deviation alone as a correction (its displacement is D): its size over the tile is the drift. */
	public PolynomialModel deviation() {
		return new PolynomialModel(width, height, prior.degree(), p);
	}

	@Override
	public String type() {
		return updated.type();
	}

	@Override
	public String[] parameterNames() {
		return updated.parameterNames();
	}

	@Override
	public double[] reportValues() {
		return updated.parameters();
	}

	@Override
	public LensModel withParameters(final double[] parameters) {
		return new PriorDeviationModel(prior, parameters);
	}

	@Override
	public void apply(final double x, final double y, final double[] out) {
		updated.apply(x, y, out);
	}

	@Override
	public void parameterJacobian(final double x, final double y, final double[] dx, final double[] dy) {
		updated.parameterJacobian(x, y, dx, dy);
	}

	@Override
	public void pointJacobian(final double x, final double y, final double[] j) {
		updated.pointJacobian(x, y, j);
	}

	@Override
	public Map<String, Object> toJson() {
		return updated.toJson();
	}
}
