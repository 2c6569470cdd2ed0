package org.overlaplens.sift;

/**
 * SIFT settings, named as mpicbg's Fiji users know them, plus Lowe's/OpenCV's thresholds. The defaults
 * work at full resolution: unlike Fiji's maxOctaveSize 1024, nothing is shrunk silently. Serializable so
 * that the Spark job sends the driver's settings to its executors as they are.
 */
public final class SiftParameters implements Cloneable, java.io.Serializable {

	private static final long serialVersionUID = 1L;

	/** Blur of each octave's first level, in that octave's pixels (Lowe: 1.6). */
	public double initialSigma = 1.6;
	/** Blur the input is assumed to have already (Lowe: 0.5). */
	public double inputSigma = 0.5;
	/** Scale steps per octave (levels where extrema are searched). */
	public int steps = 3;
	/** Octaves stop once an octave's shorter side would fall below this (mpicbg's default 64). */
	public int minOctaveSize = 64;
	/** Extrema are only searched in octaves whose longer side is at most this; unlimited by default. */
	public int maxOctaveSize = Integer.MAX_VALUE;
	/** Spatial histograms per descriptor side (4 gives 4 x 4). */
	public int fdSize = 4;
	/** Orientation bins per spatial histogram (8). */
	public int fdBins = 8;
	/** OpenCV's contrast threshold on [0,1] intensities: |DoG| * steps must reach it (0.04). */
	public double contrastThreshold = 0.04;
	/** Lowe's edge threshold r: principal curvature ratio above which a keypoint is dropped (10). */
	public double edgeThreshold = 10;
	/** Double the image before the first octave (finds more, smaller features; off by default). */
	public boolean upsample = false;
	/**
	 * All orientations 0: no rotation invariance, for tiles of one camera (they share orientation). On
	 * shifted renderings and real EM crops it matched 1-3% more distinct points than rotation-invariant
	 * features from 22-27% fewer features (no duplicates per extra orientation), hence the default.
	 */
	public boolean upright = UPRIGHT;
	/** The default of {@link #upright}, a constant for the command line's negatable --upright. */
	public static final boolean UPRIGHT = true;
	/**
	 * Whose SIFT runs: ours, or mpicbg's where it is on the classpath ({@link MpicbgSift}; Fiji ships it). Ours is
	 * the default: on the SIFT benchmark's shifted strips it found 18% more correct matches than mpicbg's, localised
	 * them better (0.252 against 0.272 px rms) with a third of its CPU time (docs/benchmarks-peers.md).
	 */
	public FeatureSource features = FeatureSource.OVERLAPLENS;
	/** Pixels read beyond a region of interest so filters near its border see real data. */
	public int roiMargin = 64;

	/** An independent copy (every field is a value). */
	public SiftParameters copy() {
		try {
			return (SiftParameters) clone();
		}
		catch (final CloneNotSupportedException e) {
			throw new AssertionError(e);
		}
	}

	/** Throws IllegalArgumentException naming the first setting out of range. */
	public void validate() {
		check(initialSigma > 0.3 && initialSigma < 20, "initialSigma", initialSigma);
		check(inputSigma >= 0 && inputSigma < initialSigma, "inputSigma", inputSigma);
		check(steps >= 1 && steps <= 16, "steps", steps);
		check(minOctaveSize >= 16, "minOctaveSize", minOctaveSize);
		check(maxOctaveSize >= minOctaveSize, "maxOctaveSize", maxOctaveSize);
		check(fdSize >= 1 && fdSize <= 8, "fdSize", fdSize);
		check(fdBins >= 2 && fdBins <= 36, "fdBins", fdBins);
		check(contrastThreshold >= 0, "contrastThreshold", contrastThreshold);
		check(edgeThreshold >= 1, "edgeThreshold", edgeThreshold);
		check(roiMargin >= 0, "roiMargin", roiMargin);
	}

	private static void check(final boolean ok, final String name, final double value) {
		if (!ok) throw new IllegalArgumentException("SIFT parameter " + name + " = " + value + " is out of range");
	}
}
