package org.overlaplens.report;

import java.util.Locale;

import org.overlaplens.fit.LensFit;

/** A lens model's parameters in words, with their units: the page's tables and the console's fit line. */
public final class ModelText {

	private ModelText() {}

	/** The model's parameters with their standard errors, e.g. "K = 2.001e-11 +- 4e-15, xc = ...". */
	public static String describe(final LensFit fit) {
		final String[] names = fit.model.reportNames();
		final StringBuilder sb = new StringBuilder();
		for (int i = 0; i < names.length; i++) {
			if (i > 0) sb.append(", ");
			sb.append(names[i]).append(" = ").append(String.format(Locale.ROOT, "%.4g", fit.modelValues[i]));
			if (fit.modelStandardErrors != null && i < fit.modelStandardErrors.length)
				sb.append(String.format(Locale.ROOT, " +- %.2g", fit.modelStandardErrors[i]));
			sb.append(unit(names[i]));
		}
		return sb.toString();
	}

	/** The unit of a reported parameter, with a leading space ("" where it has none or is unknown). */
	public static String unit(final String name) {
		switch (name) {
			case "K":
			case "K1":
				return " px^-2";
			case "K2":
				return " px^-4";
			case "xc":
			case "yc":
				return " px";
			default:
				return "";
		}
	}
}
