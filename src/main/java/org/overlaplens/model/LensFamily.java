package org.overlaplens.model;

import java.util.Locale;
import java.util.Map;

import org.overlaplens.OverlapLensException;

/**
 * The lens model families, as {@code --model}, the Fiji command and result.json's {@code model.type} spell
 * them: how many parameters each has, its identity (the start of every fit) and how its "model" object
 * of result.json is read ({@link LensModel#toJson()} writes it). A new family is one constant here plus
 * its {@link LensModel} class.
 */
public enum LensFamily {
	/** The report's eq. (1)-(2): K and the centre. */
	DIVISION {
		@Override
		public LensModel identity(final int width, final int height, final int degree) {
			return new RadialDivisionModel(width, height, 1, new double[3]);
		}

		@Override
		LensModel read(final int w, final int h, final Map<String, Object> m, final Object file) {
			final double[] c = ModelJson.numbers(m, "center", 2, file);
			return RadialDivisionModel.division(w, h, ModelJson.number(m, "K", file), c[0], c[1]);
		}
	},
	/** Eq. (1)-(2) with a second term K2 r^4. */
	DIVISION2 {
		@Override
		public LensModel identity(final int width, final int height, final int degree) {
			return new RadialDivisionModel(width, height, 2, new double[4]);
		}

		@Override
		LensModel read(final int w, final int h, final Map<String, Object> m, final Object file) {
			final double[] c = ModelJson.numbers(m, "center", 2, file);
			return RadialDivisionModel.division2(w, h, ModelJson.number(m, "K1", file), ModelJson.number(m, "K2", file),
				c[0], c[1]);
		}
	},
	/** Brown-Conrady: k1, k2 radial, p1, p2 tangential about the tile middle. */
	BROWN {
		@Override
		public LensModel identity(final int width, final int height, final int degree) {
			return new BrownConradyModel(width, height, new double[4]);
		}

		@Override
		LensModel read(final int w, final int h, final Map<String, Object> m, final Object file) {
			return new BrownConradyModel(w, h, new double[] { ModelJson.number(m, "k1", file), ModelJson.number(m, "k2",
				file), ModelJson.number(m, "p1", file), ModelJson.number(m, "p2", file) });
		}
	},
	/** A free 2-D polynomial of the given degree per coordinate. */
	POLYNOMIAL {
		@Override
		public LensModel identity(final int width, final int height, final int degree) {
			return PolynomialModel.identity(width, height, degree);
		}

		@Override
		LensModel read(final int w, final int h, final Map<String, Object> m, final Object file) {
			final double d = ModelJson.number(m, "degree", file);
			if (d < 2 || d > 12 || d != Math.rint(d))
				throw OverlapLensException.inFile(file, "model.degree must be an integer from 2 to 12");
			final int n = PolynomialModel.termCount((int) d);
			final double[] a = ModelJson.numbers(m, "coefficients_x", n, file);
			final double[] b = ModelJson.numbers(m, "coefficients_y", n, file);
			final double[] p = new double[2 * n];
			System.arraycopy(a, 0, p, 0, n);
			System.arraycopy(b, 0, p, n, n);
			return new PolynomialModel(w, h, (int) d, p);
		}
	};

	/** The identity model of this family on a w x h tile (degree: the polynomial's only). */
	public abstract LensModel identity(int width, int height, int degree);

	/** Reads model fields of result.json (type and tile_size already read). */
	abstract LensModel read(int width, int height, Map<String, Object> model, Object file);

	/** Parameters of the family's model (degree: the polynomial's only). */
	public int parameterCount(final int degree) {
		return identity(2, 2, degree).parameterCount();
	}

	/** The family as spelled on the command line and in result.json. */
	@Override
	public String toString() {
		return name().toLowerCase(Locale.ROOT);
	}

	/** The family of this spelling, or null. */
	public static LensFamily find(final String type) {
		return org.overlaplens.util.Choices.find(values(), type);
	}

	/** The family of a model ({@link LensModel#type()}). */
	public static LensFamily of(final LensModel model) {
		final LensFamily f = find(model.type());
		if (f == null) throw new IllegalStateException("model type " + model.type() + " has no LensFamily");
		return f;
	}
}
