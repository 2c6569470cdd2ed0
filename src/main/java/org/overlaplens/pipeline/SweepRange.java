package org.overlaplens.pipeline;

import org.overlaplens.OverlapLensException;

/** A grid axis written START:STOP:STEP (inclusive), as in {@code --sweep-dx -50:50:5}. */
public final class SweepRange {

	public final double start, stop, step;

	public SweepRange(final double start, final double stop, final double step) {
		if (!(step > 0) || !Double.isFinite(step) || stop < start || !Double.isFinite(start) || !Double.isFinite(stop))
			throw new OverlapLensException("sweep range " + start + ":" + stop + ":" + step +
				" needs START <= STOP and STEP > 0");
		this.start = start;
		this.stop = stop;
		this.step = step;
	}

	public static SweepRange parse(final String option, final String text) {
		final String[] f = text.split(":");
		if (f.length != 3) throw OverlapLensException.badOption(option + " '" + text + "': expected START:STOP:STEP");
		try {
			return new SweepRange(Double.parseDouble(f[0]), Double.parseDouble(f[1]), Double.parseDouble(f[2]));
		}
		catch (final NumberFormatException e) {
			throw OverlapLensException.badOption(option + " '" + text + "': expected three numbers START:STOP:STEP");
		}
	}

	/** The number of grid values, as a double (a step of 1e-300 gives far more than an int holds). */
	public double count() {
		return Math.floor((stop - start) / step + 1e-9) + 1;
	}

	public double[] values() {
		if (count() > 100_000) throw new OverlapLensException("sweep range " + this + " has too many cells");
		final int n = (int) count();
		final double[] v = new double[n];
		for (int i = 0; i < n; i++) v[i] = start + i * step;
		return v;
	}

	@Override
	public String toString() {
		return fmt(start) + ":" + fmt(stop) + ":" + fmt(step);
	}

	private static String fmt(final double d) {
		return d == Math.rint(d) ? Long.toString((long) d) : Double.toString(d);
	}
}
