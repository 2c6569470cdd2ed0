package org.overlaplens.fit;

import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.Map;

/** Summary of per-match residual magnitudes in raw pixels: rms, median, 95th percentile, max. */
public final class ResidualStats {

	public final int count;
	public final double rms, median, p95, max;

	public ResidualStats(final double[] values) {
		final double[] v = values.clone();
		Arrays.sort(v);
		count = v.length;
		double ss = 0;
		for (final double x : v) ss += x * x;
		rms = count == 0 ? Double.NaN : Math.sqrt(ss / count);
		median = quantile(v, 0.5);
		p95 = quantile(v, 0.95);
		max = count == 0 ? Double.NaN : v[count - 1];
	}

	/** Linear-interpolated quantile of sorted values. */
	static double quantile(final double[] sorted, final double f) {
		if (sorted.length == 0) return Double.NaN;
		final double pos = f * (sorted.length - 1);
		final int i = (int) Math.floor(pos);
		if (i >= sorted.length - 1) return sorted[sorted.length - 1];
		return sorted[i] + (pos - i) * (sorted[i + 1] - sorted[i]);
	}

	static double median(final double[] values) {
		final double[] v = values.clone();
		Arrays.sort(v);
		return quantile(v, 0.5);
	}

	public Map<String, Object> toJson() {
		final Map<String, Object> m = new LinkedHashMap<>();
		m.put("rms", rms);
		m.put("median", median);
		m.put("p95", p95);
		m.put("max", max);
		return m;
	}

	@Override
	public String toString() {
		return String.format("rms %.3f median %.3f p95 %.3f max %.3f px (%d)", rms, median, p95, max, count);
	}
}
