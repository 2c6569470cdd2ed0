package org.overlaplens.fit;

import java.util.Arrays;
import java.util.HashMap;
import java.util.IdentityHashMap;
import java.util.List;
import java.util.Map;

import org.overlaplens.match.PointMatch;

/**
 * Per match, after the fit: its raw-pixel residual sqrt((|e_ab|^2 + |e_ba|^2) / 2) at the fitted model and
 * placements (the quantity result.json's residual_px summarises over the inliers) and whether the fit kept it
 * as an inlier (outlier rejection; every match for the mean-distance objective). For matches.csv's
 * {@code residual_px} and {@code inlier} columns. An exact repeat of another match (counted once by the fit,
 * {@link DegenerateMatches}) has the residual of its first copy and is no inlier itself, so the inliers listed
 * are as many as result.json's {@code matches.inliers}.
 */
public final class MatchResiduals {

	private final double[] residual;
	private final boolean[] inlier;
	/** The fitted matches (same objects) -> their row; by value (both orientations) for repeats. */
	private final Map<PointMatch, Integer> fitted;
	private final Map<List<Object>, Integer> byValue;

	/** The fit's own arrays, in the order of its (distinct) matches; bound to them by {@link #of(List)}. */
	MatchResiduals(final double[] residual, final boolean[] inlier) {
		this(residual, inlier, null, null);
	}

	private MatchResiduals(final double[] residual, final boolean[] inlier, final Map<PointMatch, Integer> fitted,
		final Map<List<Object>, Integer> byValue)
	{
		this.residual = residual;
		this.inlier = inlier;
		this.fitted = fitted;
		this.byValue = byValue;
	}

	/** The residuals of the problem's matches at the solution, with its inlier flags. */
	static MatchResiduals at(final ReprojectionProblem pr, final Solution s) {
		final double[] rho = new double[pr.n];
		pr.evaluate(s.theta, pr.unitWeights(), new double[4 * pr.n], null, rho);
		return new MatchResiduals(rho, s.inlier.clone());
	}

	/** The same, looked up by the fitted matches themselves ({@code matches.get(i)} is row i). */
	MatchResiduals of(final List<PointMatch> matches) {
		if (matches.size() != residual.length) throw new IllegalArgumentException(matches.size() + " matches for " +
			residual.length + " residuals");
		final Map<PointMatch, Integer> f = new IdentityHashMap<>();
		final Map<List<Object>, Integer> v = new HashMap<>();
		for (int i = 0; i < matches.size(); i++) {
			final PointMatch m = matches.get(i);
			f.put(m, i);
			v.putIfAbsent(key(m.tileA, m.xa, m.ya, m.tileB, m.xb, m.yb), i);
			v.putIfAbsent(key(m.tileB, m.xb, m.yb, m.tileA, m.xa, m.ya), i);
		}
		return new MatchResiduals(residual, inlier, f, v);
	}

	private static List<Object> key(final String a, final double xa, final double ya, final String b,
		final double xb, final double yb)
	{
		return Arrays.<Object> asList(a, xa, ya, b, xb, yb);
	}

	/** Row of a match the fit saw (itself, or an exact repeat of one), else -1. */
	private int row(final PointMatch m) {
		final Integer i = fitted.get(m);
		if (i != null) return i;
		final Integer j = byValue.get(key(m.tileA, m.xa, m.ya, m.tileB, m.xb, m.yb));
		return j == null ? -1 : j;
	}

	/** The match's residual in px after the fit; NaN for a match the fit did not see. */
	public double residualPx(final PointMatch m) {
		final int i = row(m);
		return i < 0 ? Double.NaN : residual[i];
	}

	/** Whether the fit used this match (an exact repeat of one is not used again). */
	public boolean inlier(final PointMatch m) {
		final Integer i = fitted.get(m);
		return i != null && inlier[i];
	}
}
