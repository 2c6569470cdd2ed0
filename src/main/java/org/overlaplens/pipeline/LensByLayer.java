package org.overlaplens.pipeline;

import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;

import org.apache.commons.math3.distribution.ChiSquaredDistribution;
import org.apache.commons.math3.linear.Array2DRowRealMatrix;
import org.apache.commons.math3.linear.EigenDecomposition;
import org.apache.commons.math3.linear.RealMatrix;
import org.overlaplens.fit.LensFit;
import org.overlaplens.model.LensModel;
import org.overlaplens.plot.ErrorBarPanels;
import org.overlaplens.util.CsvWriter;
import org.overlaplens.util.Encoder;
import org.overlaplens.util.NumberText;

/**
 * The lens over a dataset (estimate --all-layers): every layer's own model beside the pooled one, and
 * which layers' models differ from the rest beyond their uncertainty (a camera moved, refocused or changed
 * mid-dataset). The comparison is in the model's report parameters with their covariance (standard errors
 * and correlations, sigma^2 (J^T J)^-1): a layer is tested against the linearised pool of the other
 * consistent layers, m = (sum P_k)^-1 sum P_k theta_k with P_k = C_k^-1, by chi^2 = d^T (C_l + C_m)^-1 d,
 * d = theta_l - m (independent, so the covariances add). The layer with the smallest p-value below
 * {@link #P_DIFFERS} is flagged and left out of the reference, and the test is repeated, so a changed layer
 * does not drag the reference (as it drags the pooled fit) and make the others look changed; of two layers
 * that differ neither can be the reference, and both are flagged. Layers of another family than the pooled
 * model (--model auto) are not compared.
 */
public final class LensByLayer {

	/** The p-value below which a layer's model differs: 1 in 1000 consistent layers is flagged by chance. */
	public static final double P_DIFFERS = 1e-3;

	public static final String CONSISTENT = "consistent", DIFFERS = "differs", OTHER_FAMILY = "other family",
		ALONE = "no other layer";

	/** One layer's row. */
	public static final class Row {
		public final double z;
		public final LensFit fit;
		/** Largest |C(p) - p| over the tile's four corners (px), and its standard error. */
		public final double cornerPx, cornerSe;
		/** The test against the other consistent layers; NaN when not compared. */
		public double chi2 = Double.NaN, p = Double.NaN;
		public int dof;
		public String verdict;

		Row(final double z, final LensFit fit) {
			this.z = z;
			this.fit = fit;
			final double[] c = corner(fit);
			cornerPx = c[0];
			cornerSe = c[1];
		}

		public boolean differs() {
			return DIFFERS.equals(verdict);
		}

		@Override
		public String toString() {
			return "z " + NumberText.integerOrShortest(z) + ": " + fit.model.type() + " " + Arrays.toString(fit.modelValues) +
				" +- " + Arrays.toString(fit.modelStandardErrors) + ", corner " + NumberText.significant(cornerPx, 4) +
				" +- " + NumberText.significant(cornerSe, 2) + " px, chi2 " + NumberText.significant(chi2, 4) + " (" + dof +
				"), p " + NumberText.significant(p, 3) + ": " + verdict;
		}
	}

	public final LensFit pooled;
	public final List<Row> rows;

	private LensByLayer(final LensFit pooled, final List<Row> rows) {
		this.pooled = pooled;
		this.rows = Collections.unmodifiableList(rows);
	}

	/** Compares each layer's fit (z ascending or as given) with the others'. */
	public static LensByLayer of(final LensFit pooled, final List<Double> z, final List<LensFit> layers) {
		if (z.size() != layers.size()) throw new IllegalArgumentException(z.size() + " z for " + layers.size() + " fits");
		final List<Row> rows = new ArrayList<>();
		for (int i = 0; i < z.size(); i++) rows.add(new Row(z.get(i), layers.get(i)));
		final String type = pooled.model.type();
		final List<Row> same = new ArrayList<>();
		for (final Row r : rows) {
			if (r.fit.model.type().equals(type)) same.add(r);
			else r.verdict = OTHER_FAMILY;
		}
		// the parameters in units of the pooled standard errors, so K (1e-11) and the centre (1e3 px) are alike
		final double[] unit = pooled.modelStandardErrors.clone();
		for (int a = 0; a < unit.length; a++) if (!(unit[a] > 0) || !Double.isFinite(unit[a])) unit[a] = 1;
		final List<Row> reference = new ArrayList<>(same), flagged = new ArrayList<>();
		while (true) {
			Row worst = null;
			for (final Row r : reference) {
				test(r, reference, unit);
				if (r.dof > 0 && r.p < P_DIFFERS && (worst == null || r.chi2 / r.dof > worst.chi2 / worst.dof)) worst = r;
			}
			if (worst == null) break;
			// two that differ: neither is the reference, both keep their test against the other
			if (reference.size() == 2) {
				flagged.addAll(reference);
				reference.clear();
				break;
			}
			reference.remove(worst);
			flagged.add(worst);
		}
		for (final Row r : same) {
			if (flagged.contains(r)) {
				if (!reference.isEmpty()) test(r, reference, unit);
				r.verdict = DIFFERS;
			}
			else r.verdict = r.dof == 0 ? ALONE : CONSISTENT;
		}
		return new LensByLayer(pooled, rows);
	}

	/** The flagged layers' z. */
	public List<Double> differing() {
		final List<Double> out = new ArrayList<>();
		for (final Row r : rows) if (r.differs()) out.add(r.z);
		return out;
	}

	/** chi^2 of r against the pool of the reference layers other than r. */
	private static void test(final Row r, final List<Row> reference, final double[] unit) {
		final int n = unit.length;
		final double[][] info = new double[n][n];
		final double[] rhs = new double[n];
		int others = 0;
		for (final Row k : reference) {
			if (k == r) continue;
			others++;
			final double[][] pk = pseudoInverse(covariance(k.fit, unit)).inverse;
			final double[] t = scaled(k.fit.modelValues, unit);
			for (int a = 0; a < n; a++) for (int b = 0; b < n; b++) {
				info[a][b] += pk[a][b];
				rhs[a] += pk[a][b] * t[b];
			}
		}
		if (others == 0) {
			r.dof = 0;
			r.chi2 = r.p = Double.NaN;
			return;
		}
		final double[][] cm = pseudoInverse(info).inverse;
		final double[] m = new double[n];
		for (int a = 0; a < n; a++) for (int b = 0; b < n; b++) m[a] += cm[a][b] * rhs[b];
		final double[][] v = covariance(r.fit, unit);
		for (int a = 0; a < n; a++) for (int b = 0; b < n; b++) v[a][b] += cm[a][b];
		final PseudoInverse vi = pseudoInverse(v);
		final double[] d = scaled(r.fit.modelValues, unit);
		for (int a = 0; a < n; a++) d[a] -= m[a];
		double chi2 = 0;
		for (int a = 0; a < n; a++) for (int b = 0; b < n; b++) chi2 += d[a] * vi.inverse[a][b] * d[b];
		r.chi2 = chi2;
		r.dof = vi.rank;
		r.p = vi.rank == 0 ? Double.NaN : 1 - new ChiSquaredDistribution(null, vi.rank).cumulativeProbability(chi2);
	}

	/** Covariance of the report parameters (se_a se_b corr_ab) in the given units. */
	private static double[][] covariance(final LensFit f, final double[] unit) {
		final int n = unit.length;
		final double[][] c = new double[n][n];
		for (int a = 0; a < n; a++) for (int b = 0; b < n; b++)
			c[a][b] = f.modelStandardErrors[a] * f.modelStandardErrors[b] * f.modelCorrelation[a][b] / (unit[a] * unit[b]);
		return c;
	}

	private static double[] scaled(final double[] v, final double[] unit) {
		final double[] out = new double[v.length];
		for (int a = 0; a < v.length; a++) out[a] = v[a] / unit[a];
		return out;
	}

	private static final class PseudoInverse {
		final double[][] inverse;
		final int rank;

		PseudoInverse(final double[][] inverse, final int rank) {
			this.inverse = inverse;
			this.rank = rank;
		}
	}

	/** Symmetric pseudo-inverse dropping eigenvalues below 1e-12 of the largest (unconstrained directions). */
	private static PseudoInverse pseudoInverse(final double[][] m) {
		final int n = m.length;
		final double[][] out = new double[n][n];
		for (final double[] row : m) for (final double v : row) if (!Double.isFinite(v)) return new PseudoInverse(out, 0);
		final EigenDecomposition e = new EigenDecomposition(new Array2DRowRealMatrix(m, true));
		final double[] ev = e.getRealEigenvalues();
		double max = 0;
		for (final double v : ev) max = Math.max(max, v);
		final RealMatrix vec = e.getV();
		int rank = 0;
		for (int k = 0; k < n; k++) {
			if (!(ev[k] > 1e-12 * max)) continue;
			rank++;
			for (int a = 0; a < n; a++) for (int b = 0; b < n; b++)
				out[a][b] += vec.getEntry(a, k) * vec.getEntry(b, k) / ev[k];
		}
		return new PseudoInverse(out, rank);
	}

	/**
	 * The correction's largest shift |C(p) - p| over the tile's corners and its standard error, propagated
	 * linearly from the parameters' covariance (normalised parameters: C_rep / |scale_a scale_b|).
	 */
	static double[] corner(final LensFit f) {
		final LensModel m = f.model;
		final int n = m.parameterCount();
		final double[] scale = m.reportScale();
		final double[] out = new double[2], dx = new double[n], dy = new double[n];
		double best = -1, bestSe = Double.NaN;
		for (final double x : new double[] { 0, m.width }) for (final double y : new double[] { 0, m.height }) {
			m.apply(x, y, out);
			final double ux = out[0] - x, uy = out[1] - y, len = Math.hypot(ux, uy);
			if (!(len > best)) continue;
			best = len;
			m.parameterJacobian(x, y, dx, dy);
			final double[] g = new double[n];
			for (int j = 0; j < n; j++) g[j] = len > 0 ? (ux * dx[j] + uy * dy[j]) / len : Math.hypot(dx[j], dy[j]);
			double var = 0;
			for (int a = 0; a < n; a++) for (int b = 0; b < n; b++) var += g[a] * g[b] * f.modelStandardErrors[a] *
				f.modelStandardErrors[b] * f.modelCorrelation[a][b] / Math.abs(scale[a] * scale[b]);
			bestSe = Math.sqrt(Math.max(0, var));
		}
		return new double[] { best, bestSe };
	}

	/** The CSV's header for the pooled model's parameters. */
	public String header() {
		final StringBuilder h = new StringBuilder("z,model,matches,inliers");
		for (final String name : pooled.model.reportNames()) h.append(',').append(name).append(',').append(name)
			.append("_se");
		h.append(",corner_px,corner_px_se,chi2,dof,p_value,verdict");
		// --prior: each layer's deviation from the prior, its verdict, and the first layer (z order) that drifted
		if (pooled.prior() != null) h.append(",deviation_max_px,deviation_uncertainty_max_px,prior_verdict,first_drift");
		return h.toString();
	}

	/**
	 * lens_by_layer.csv: one row per layer, then the pooled model ("pooled" in z); the parameters are the
	 * pooled model's (empty for a layer of another family).
	 */
	public Encoder csv() {
		final String[] names = pooled.model.reportNames();
		return CsvWriter.encode(header(), csv -> {
			final Double first = firstDrift();
			for (final Row r : rows) {
				csv.add(NumberText.integerOrShortest(r.z));
				values(csv, r.fit, names.length, r.cornerPx, r.cornerSe);
				csv.add(num(r.chi2)).add(r.dof).add(num(r.p)).add(r.verdict);
				if (pooled.prior() != null) prior(csv, r.fit).add(first != null && first == r.z ? "yes" : "");
				csv.endRow();
			}
			final double[] c = corner(pooled);
			csv.add("pooled");
			values(csv, pooled, names.length, c[0], c[1]);
			csv.add("").add("").add("").add("");
			if (pooled.prior() != null) prior(csv, pooled).add("");
			csv.endRow();
		});
	}

	/**
	 * --prior: the z of the first layer, in row order, whose fit against the prior is drifted or prior_contradicted
	 * (null: none, or no prior).
	 */
	public Double firstDrift() {
		if (pooled.prior() == null) return null;
		for (final Row r : rows) if (r.fit.prior() != null && !org.overlaplens.fit.PriorVerdict.HOLDS.equals(org
			.overlaplens.fit.PriorVerdict.of(r.fit).decision) && !org.overlaplens.fit.PriorVerdict.INSUFFICIENT.equals(org
				.overlaplens.fit.PriorVerdict.of(r.fit).decision)) return r.z;
		return null;
	}

	private static CsvWriter prior(final CsvWriter csv, final LensFit f) {
		if (f.prior() == null) return csv.add("").add("").add("");
		return csv.add(num(f.prior().deviation[1])).add(num(f.prior().uncertainty[1])).add(org.overlaplens.fit
			.PriorVerdict.of(f).decision);
	}

	private void values(final CsvWriter csv, final LensFit f, final int n, final double corner, final double cornerSe) {
		csv.add(f.model.type()).add(f.total).add(f.inliers);
		final boolean same = f.model.type().equals(pooled.model.type());
		for (int a = 0; a < n; a++) {
			csv.add(same ? num(f.modelValues[a]) : "");
			csv.add(same ? num(f.modelStandardErrors[a]) : "");
		}
		csv.add(num(corner)).add(num(cornerSe));
	}

	private static String num(final double v) {
		return Double.isNaN(v) ? "" : NumberText.integerOrSignificant(v, 6);
	}

	/**
	 * lens_by_layer.png: the correction's largest corner shift and (radial families) the distortion centre
	 * against z, +-1 standard error, the pooled model dashed, the differing layers in red.
	 */
	public BufferedImage figure() {
		final int n = rows.size();
		final double[] z = new double[n], corner = new double[n], cornerSe = new double[n];
		final boolean[] flagged = new boolean[n];
		final List<String> names = Arrays.asList(pooled.model.reportNames());
		final int xc = names.indexOf("xc"), yc = names.indexOf("yc");
		final double[][] centre = new double[4][n];
		for (int i = 0; i < n; i++) {
			final Row r = rows.get(i);
			z[i] = r.z;
			corner[i] = r.cornerPx;
			cornerSe[i] = r.cornerSe;
			flagged[i] = r.differs();
			final boolean same = r.fit.model.type().equals(pooled.model.type());
			if (xc >= 0) {
				centre[0][i] = same ? r.fit.modelValues[xc] : Double.NaN;
				centre[1][i] = same ? r.fit.modelStandardErrors[xc] : Double.NaN;
				centre[2][i] = same ? r.fit.modelValues[yc] : Double.NaN;
				centre[3][i] = same ? r.fit.modelStandardErrors[yc] : Double.NaN;
			}
		}
		final ErrorBarPanels f = new ErrorBarPanels("The lens by layer (" + pooled.model.type() + "; +-1 standard error)",
			"z (layer)", z, flagged, "differs from the other layers");
		f.panel("largest corner shift (px)").series("correction at the corners", corner, cornerSe, corner(pooled)[0]);
		if (xc >= 0 && yc >= 0) f.panel("distortion centre (px)").series("xc", centre[0], centre[1], pooled.modelValues[xc])
			.series("yc", centre[2], centre[3], pooled.modelValues[yc]);
		return f.render(900, 260);
	}

	@Override
	public String toString() {
		return rows.size() + " layers, differing: " + Arrays.toString(differing().toArray());
	}
}
