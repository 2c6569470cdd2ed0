package org.overlaplens.sift;

import java.util.ArrayList;
import java.util.List;

import boofcv.abst.feature.detdesc.ConfigCompleteSift;
import boofcv.abst.feature.detdesc.DetectDescribePoint;
import boofcv.factory.feature.detdesc.FactoryDetectDescribe;
import boofcv.struct.feature.TupleDesc_F64;
import boofcv.struct.image.GrayF32;
import georegression.struct.point.Point2D_F64;

/** BoofCV's SIFT as a reference (test scope only): keypoint positions and radii of an image. */
final class BoofSift {

	private BoofSift() {}

	/** BoofCV's SIFT without upsampling (first octave 0, like ours), no cap on the feature count. */
	static DetectDescribePoint<GrayF32, TupleDesc_F64> create() {
		final ConfigCompleteSift c = new ConfigCompleteSift(0, 5, 3);
		c.detector.maxFeaturesPerScale = 0;
		c.detector.maxFeaturesAll = 0;
		return FactoryDetectDescribe.sift(c, GrayF32.class);
	}

	/** Runs BoofCV on an image (values in 0..1 are scaled to 0..255, BoofCV's usual range). */
	static List<double[]> detect(final float[] pixels, final int w, final int h) {
		final DetectDescribePoint<GrayF32, TupleDesc_F64> d = create();
		d.detect(toGray(pixels, w, h));
		final List<double[]> out = new ArrayList<>();
		for (int i = 0; i < d.getNumberOfFeatures(); i++) {
			final Point2D_F64 p = d.getLocation(i);
			out.add(new double[] { p.x, p.y, d.getRadius(i) });
		}
		return out;
	}

	static GrayF32 toGray(final float[] pixels, final int w, final int h) {
		final GrayF32 g = new GrayF32(w, h);
		for (int i = 0; i < pixels.length; i++)
			g.data[i] = 255 * pixels[i];
		return g;
	}

	/** Times BoofCV single-threaded (twice, the first warms the JIT), then with its own threads. */
	static void benchmark(final float[] pixels, final int w, final int h) {
		final GrayF32 g = toGray(pixels, w, h);
		for (int run = 0; run < 3; run++) {
			boofcv.concurrency.BoofConcurrency.USE_CONCURRENT = run == 2;
			final DetectDescribePoint<GrayF32, TupleDesc_F64> d = create();
			System.gc();
			final SiftBenchmark.HeapWatch watch = new SiftBenchmark.HeapWatch();
			final long cpu0 = SiftBenchmark.processCpuNanos();
			final long t = System.nanoTime();
			d.detect(g);
			final double sec = (System.nanoTime() - t) * 1e-9;
			final double cpu = (SiftBenchmark.processCpuNanos() - cpu0) * 1e-9;
			watch.stop();
			System.out.printf("BoofCV SIFT (first octave 0, 3 scales, %s): %.2f s wall, %.2f s process CPU, %d " +
				"features, peak heap %.0f MB%n", run == 2 ? "its own threads" : "1 thread", sec, cpu, d.getNumberOfFeatures(),
				watch.peakMb());
		}
	}
}
