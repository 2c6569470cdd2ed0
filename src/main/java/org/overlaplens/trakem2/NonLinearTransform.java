package org.overlaplens.trakem2;

import java.util.Arrays;

import org.overlaplens.model.PointMap;

/**
 * The data string of TrakEM2's {@code lenscorrection.NonLinearTransform} (the same maths as
 * {@code mpicbg.trakem2.transform.NonLinearCoordinateTransform}), see docs/trakem2.md:
 * {@code d L b0x b0y ... b(L-1)x b(L-1)y normMean[0..L-1] normVar[0..L-1] width height}, with the
 * features f_k = (m_k - normMean[k]) / normVar[k] of the monomials m = x, y, x^2, xy, y^2, x^3, ...
 * and a last, constant feature 100.
 */
public final class NonLinearTransform implements PointMap {

	/** The TrakEM2 class name this data string belongs to. */
	public static final String CLASS_NAME = "lenscorrection.NonLinearTransform";
	/** The mpicbg class with the same data string (render's calibrations use it). */
	public static final String MPICBG_CLASS_NAME = "mpicbg.trakem2.transform.NonLinearCoordinateTransform";

	/** Value of the constant feature (TrakEM2's choice; the constant coefficient is scaled by it). */
	public static final double CONSTANT_FEATURE = 100;

	private final int degree, width, height;
	/** beta[k] = {b_k.x, b_k.y}, normMean[k], normVar[k] for k = 0..L-1. */
	private final double[][] beta;
	private final double[] normMean, normVar;

	public NonLinearTransform(final int degree, final double[][] beta, final double[] normMean,
		final double[] normVar, final int width, final int height)
	{
		final int l = featureCount(degree);
		if (degree < 1) throw new IllegalArgumentException("degree must be at least 1");
		if (beta.length != l || normMean.length != l || normVar.length != l)
			throw new IllegalArgumentException("degree " + degree + " needs " + l + " features");
		this.degree = degree;
		this.width = width;
		this.height = height;
		this.beta = new double[l][];
		for (int k = 0; k < l; k++) {
			if (beta[k].length != 2) throw new IllegalArgumentException("each coefficient is an (x, y) pair");
			this.beta[k] = beta[k].clone();
		}
		this.normMean = normMean.clone();
		this.normVar = normVar.clone();
		for (int k = 0; k < l - 1; k++)
			if (normVar[k] == 0 || !Double.isFinite(normVar[k]))
				throw new IllegalArgumentException("normVar[" + k + "] must be finite and non-zero");
	}

	/** L = (d+1)(d+2)/2: the monomials of degree 1..d plus the constant. */
	public static int featureCount(final int degree) {
		return (degree + 1) * (degree + 2) / 2;
	}

	public int degree() {
		return degree;
	}

	public int width() {
		return width;
	}

	public int height() {
		return height;
	}

	public double[][] beta() {
		final double[][] b = new double[beta.length][];
		for (int k = 0; k < beta.length; k++) b[k] = beta[k].clone();
		return b;
	}

	public double[] normMean() {
		return normMean.clone();
	}

	public double[] normVar() {
		return normVar.clone();
	}

	/** The raw monomials x, y, x^2, xy, y^2, x^3, x^2 y, ... (L-1 of them) into m. */
	static void monomials(final int degree, final double x, final double y, final double[] m) {
		int k = 0;
		for (int i = 1; i <= degree; i++)
			for (int j = i; j >= 0; j--)
				m[k++] = pow(x, j) * pow(y, i - j);
	}

	private static double pow(final double v, final int e) {
		double r = 1;
		for (int i = 0; i < e; i++) r *= v;
		return r;
	}

	@Override
	public void apply(final double x, final double y, final double[] out) {
		final int l = beta.length;
		final double[] m = new double[l - 1];
		monomials(degree, x, y, m);
		double sx = 0, sy = 0;
		for (int k = 0; k < l - 1; k++) {
			final double f = (m[k] - normMean[k]) / normVar[k];
			sx += f * beta[k][0];
			sy += f * beta[k][1];
		}
		sx += CONSTANT_FEATURE * beta[l - 1][0];
		sy += CONSTANT_FEATURE * beta[l - 1][1];
		out[0] = sx;
		out[1] = sy;
	}

	/**
	 * The data string as TrakEM2 writes it: fields separated by single spaces, each followed by a space
	 * (so the string ends in one), integers without a decimal point, values as Double.toString.
	 */
	public String format() {
		final StringBuilder b = new StringBuilder(40 * (4 * beta.length + 4));
		b.append(degree).append(' ').append(beta.length).append(' ');
		for (final double[] bk : beta) b.append(bk[0]).append(' ').append(bk[1]).append(' ');
		for (final double v : normMean) b.append(v).append(' ');
		for (final double v : normVar) b.append(v).append(' ');
		b.append(width).append(' ').append(height).append(' ');
		return b.toString();
	}

	/**
	 * Parses a data string strictly: single spaces between fields (a trailing space is allowed),
	 * integer fields without a decimal point, exactly 4 + 4L fields.
	 *
	 * @throws IllegalArgumentException naming the offending field
	 */
	public static NonLinearTransform parse(final String data) {
		if (data == null || data.isEmpty()) throw new IllegalArgumentException("empty data string");
		String s = data;
		if (s.endsWith(" ")) s = s.substring(0, s.length() - 1);
		if (s.isEmpty() || s.startsWith(" ")) throw new IllegalArgumentException("data string starts with a space");
		if (s.contains("  ")) throw new IllegalArgumentException("data string has a double space (fields must be separated by one)");
		if (s.indexOf('\t') >= 0 || s.indexOf('\n') >= 0 || s.indexOf('\r') >= 0)
			throw new IllegalArgumentException("data string fields must be separated by single spaces");
		final String[] f = s.split(" ", -1);
		if (f.length < 2) throw new IllegalArgumentException("data string has only " + f.length + " field");
		final int d = integer(f[0], "field 1 (degree)");
		if (d < 1 || d > 20) throw new IllegalArgumentException("field 1 (degree) must be 1..20, is " + d);
		final int l = integer(f[1], "field 2 (number of features L)");
		if (l != featureCount(d))
			throw new IllegalArgumentException("field 2 (number of features L) must be " + featureCount(d) +
				" for degree " + d + ", is " + l);
		final int expected = 4 + 4 * l;
		if (f.length != expected)
			throw new IllegalArgumentException("degree " + d + " needs " + expected + " fields, found " + f.length);
		final double[][] beta = new double[l][2];
		final double[] mean = new double[l], var = new double[l];
		int i = 2;
		for (int k = 0; k < l; k++) {
			beta[k][0] = real(f[i], "field " + (i + 1) + " (b" + k + ".x)");
			i++;
			beta[k][1] = real(f[i], "field " + (i + 1) + " (b" + k + ".y)");
			i++;
		}
		for (int k = 0; k < l; k++, i++) mean[k] = real(f[i], "field " + (i + 1) + " (normMean[" + k + "])");
		for (int k = 0; k < l; k++, i++) var[k] = real(f[i], "field " + (i + 1) + " (normVar[" + k + "])");
		final int w = integer(f[i], "field " + (i + 1) + " (width)");
		final int h = integer(f[i + 1], "field " + (i + 2) + " (height)");
		for (int k = 0; k < l - 1; k++)
			if (var[k] == 0) throw new IllegalArgumentException("field " + (2 + 2 * l + l + k + 1) + " (normVar[" + k + "]) is 0");
		return new NonLinearTransform(d, beta, mean, var, w, h);
	}

	private static int integer(final String s, final String what) {
		if (!s.matches("-?[0-9]{1,9}"))
			throw new IllegalArgumentException(what + " must be an integer without a decimal point, is '" + s + "'");
		return Integer.parseInt(s);
	}

	private static double real(final String s, final String what) {
		final double v;
		try {
			v = Double.parseDouble(s);
		}
		catch (final NumberFormatException e) {
			throw new IllegalArgumentException(what + " is not a number: '" + s + "'");
		}
		if (!Double.isFinite(v) || s.endsWith("d") || s.endsWith("D") || s.endsWith("f") || s.endsWith("F"))
			throw new IllegalArgumentException(what + " is not a finite number: '" + s + "'");
		return v;
	}

	@Override
	public boolean equals(final Object o) {
		if (!(o instanceof NonLinearTransform)) return false;
		final NonLinearTransform t = (NonLinearTransform) o;
		return degree == t.degree && width == t.width && height == t.height && Arrays.deepEquals(beta, t.beta) &&
			Arrays.equals(normMean, t.normMean) && Arrays.equals(normVar, t.normVar);
	}

	@Override
	public int hashCode() {
		return Arrays.deepHashCode(beta) * 31 + degree;
	}
}
