package org.overlaplens.sift;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;

class SiftTest {

	private static final int N = 384;
	private static final double DX = 3.37, DY = -1.62;
	private static final SyntheticTexture TEXTURE = SyntheticTexture.random(42, 1200, 1200);

	private static SiftParameters params(final boolean upright) {
		final SiftParameters p = new SiftParameters();
		p.upright = upright;
		return p;
	}

	@Test
	void shiftedRenderingsMatchWithSubPixelAccuracy() {
		for (final boolean upright : new boolean[] { true, false }) {
			// Noise sd 0.01 against structures of contrast 0.075..0.25 (at 0.02 the rms is about 0.35 px).
			final float[] a = TEXTURE.render(N, N, 0, 0, 1, 0.01, 1);
			final float[] b = TEXTURE.render(N, N, DX, DY, 1, 0.01, 2);
			final List<Feature> fa = Sift.extract(a, N, N, null, params(upright), 2);
			final List<Feature> fb = Sift.extract(b, N, N, null, params(upright), 2);
			final WindowMatcher.Map shift = (x, y) -> new double[] { x + DX, y + DY };
			final List<int[]> pairs = WindowMatcher.match(fa, fb, shift, 10, 200);
			final double[][] e = WindowMatcher.errors(fa, fb, pairs, shift);
			double mx = 0, my = 0, ss = 0;
			int inliers = 0;
			for (final double[] v : e) {
				if (Math.hypot(v[0], v[1]) > 2) continue; // wrong matches are the matcher's business
				mx += v[0];
				my += v[1];
				ss += v[0] * v[0] + v[1] * v[1];
				inliers++;
			}
			mx /= inliers;
			my /= inliers;
			final double rms = Math.sqrt(ss / inliers);
			final double repeat = (double) inliers / Math.min(fa.size(), fb.size());
			System.out.printf("shift test upright=%s: %d / %d features, %d matches, %d within 2 px (repeatability " +
				"%.2f), mean error (%.4f, %.4f) px, rms %.3f px%n", upright, fa.size(), fb.size(), pairs.size(), inliers,
				repeat, mx, my, rms);
			assertTrue(fa.size() > 300, "too few features: " + fa.size());
			assertTrue(inliers > 0.9 * pairs.size(), "too many wrong matches");
			assertTrue(repeat > 0.4, "repeatability " + repeat);
			assertTrue(Math.abs(mx) <= 0.05 && Math.abs(my) <= 0.05, "mean error " + mx + ", " + my);
			assertTrue(rms <= 0.3, "rms " + rms);
		}
	}

	@Test
	void descriptorDistancesSeparateTrueAndRandomPairs() {
		final float[] a = TEXTURE.render(N, N, 0, 0, 1, 0.02, 3);
		final float[] b = TEXTURE.render(N, N, DX, DY, 1, 0.02, 4);
		final List<Feature> fa = Sift.extract(a, N, N, null, params(false), 2);
		final List<Feature> fb = Sift.extract(b, N, N, null, params(false), 2);
		// True correspondences by geometry alone: same place (0.5 px), same scale (10%), same orientation.
		final List<Double> trueD = new ArrayList<>();
		for (final Feature p : fa)
			for (final Feature q : fb)
				if (Math.hypot(q.x - p.x - DX, q.y - p.y - DY) < 0.5 && Math.abs(q.scale / p.scale - 1) < 0.1 &&
					Math.abs(Math.IEEEremainder(q.orientation - p.orientation, 2 * Math.PI)) < 0.2)
					trueD.add(p.distance(q));
		final SplittableRandom rnd = new SplittableRandom(5);
		final List<Double> randomD = new ArrayList<>();
		while (randomD.size() < 2000) {
			final Feature p = fa.get(rnd.nextInt(fa.size())), q = fb.get(rnd.nextInt(fb.size()));
			if (Math.hypot(q.x - p.x, q.y - p.y) > 30) randomD.add(p.distance(q));
		}
		final double trueBelow = fraction(trueD, true), randomAbove = fraction(randomD, false);
		System.out.printf("descriptor distances: %d true pairs, %.3f below 200 (median %.0f); random pairs %.3f " +
			"above 200 (median %.0f)%n", trueD.size(), trueBelow, median(trueD), randomAbove, median(randomD));
		assertTrue(trueD.size() > 200, "true pairs " + trueD.size());
		assertTrue(trueBelow > 0.9, "true pairs below 200: " + trueBelow);
		assertTrue(randomAbove > 0.95, "random pairs above 200: " + randomAbove);
	}

	@Test
	void rotationByNinetyDegreesStillMatches() {
		final int w = 320, h = 256;
		final float[] a = TEXTURE.render(w, h, 0, 0, 1, 0.01, 6);
		// Rotate clockwise by 90 degrees: pixel (x, y) goes to (h - 1 - y, x) of an h x w image.
		final float[] b = new float[w * h];
		for (int y = 0; y < h; y++)
			for (int x = 0; x < w; x++)
				b[x * h + (h - 1 - y)] = a[y * w + x];
		final List<Feature> fa = Sift.extract(a, w, h, null, params(false), 2);
		final List<Feature> fb = Sift.extract(b, h, w, null, params(false), 2);
		final WindowMatcher.Map rot = (x, y) -> new double[] { h - 1 - y, x };
		final List<int[]> pairs = WindowMatcher.match(fa, fb, rot, 10, 200);
		int good = 0, turned = 0;
		for (final double[] e : WindowMatcher.errors(fa, fb, pairs, rot))
			if (Math.hypot(e[0], e[1]) < 0.5) good++;
		for (final int[] p : pairs) {
			final double d = fb.get(p[1]).orientation - fa.get(p[0]).orientation - Math.PI / 2;
			if (Math.abs(Math.IEEEremainder(d, 2 * Math.PI)) < 0.1) turned++;
		}
		System.out.printf("rotation 90: %d / %d features, %d matches, %d within 0.5 px, %d turned by 90 deg%n",
			fa.size(), fb.size(), pairs.size(), good, turned);
		assertTrue(good > 0.6 * Math.min(fa.size(), fb.size()), "matches at the right place: " + good);
		assertTrue(turned > 0.9 * pairs.size(), "orientations turned by 90 degrees: " + turned);
	}

	@Test
	void scaleChangeOfTwoStillMatches() {
		final int n = 256;
		final float[] a = TEXTURE.render(n, n, 0, 0, 1, 0.01, 7);
		final float[] b = TEXTURE.render(2 * n, 2 * n, 0, 0, 2, 0.01, 8);
		final List<Feature> fa = Sift.extract(a, n, n, null, params(true), 2);
		final List<Feature> fb = Sift.extract(b, 2 * n, 2 * n, null, params(true), 2);
		final WindowMatcher.Map twice = (x, y) -> new double[] { 2 * x, 2 * y };
		final List<int[]> pairs = WindowMatcher.match(fa, fb, twice, 10, 200);
		int good = 0;
		final List<Double> ratio = new ArrayList<>();
		final double[][] e = WindowMatcher.errors(fa, fb, pairs, twice);
		for (int k = 0; k < e.length; k++)
			if (Math.hypot(e[k][0], e[k][1]) < 1) {
				good++;
				ratio.add(fb.get(pairs.get(k)[1]).scale / fa.get(pairs.get(k)[0]).scale);
			}
		System.out.printf("scale 2: %d / %d features, %d matches, %d within 1 px, median scale ratio %.3f%n", fa.size(),
			fb.size(), pairs.size(), good, median(ratio));
		assertTrue(good > 0.4 * fa.size(), "matches at the right place: " + good);
		assertEquals(2, median(ratio), 0.1);
	}

	/**
	 * The first octave in chunks (issue 18: bounded memory) gives exactly the features of the whole region at once,
	 * in both strip orientations, inside a larger image (the cut sides read real pixels), at image edges, with and
	 * without orientations and upsampling; the chunks are small here so that a strip holds several.
	 */
	@Test
	void chunkedFirstOctaveGivesExactlyTheWholeRegionsFeatures() {
		final int w = 1200, h = 1100;
		final float[] a = TEXTURE.render(w, h, 0, 0, 1, 0.02, 11);
		final ArrayPixelSource src = new ArrayPixelSource(a, w, h);
		final Region[] strips = { new Region(0, 150, w, 230), new Region(400, 0, 190, h), new Region(37, 801, 1101, 170) };
		final int chunk = 256;
		for (final Region roi : strips) for (final boolean upright : new boolean[] { true, false }) {
			for (final boolean upsample : new boolean[] { false, true }) {
				if (upsample && !upright) continue; // the slowest case adds nothing the others do not test
				final SiftParameters p = params(upright);
				p.upsample = upsample;
				final int len = Math.max(roi.width, roi.height) + 2 * p.roiMargin;
				assertTrue(len > (upsample ? 1 : 2) * (chunk + 2 * Sift.halo(p)), "the test cuts " + roi + " into chunks");
				final List<Feature> whole = Sift.extract(src, roi, p, 2, 0), chunked = Sift.extract(src, roi, p, 2, chunk);
				final String what = roi + (upright ? " upright" : " oriented") + (upsample ? " upsampled" : "");
				assertTrue(whole.size() > 100, what + ": " + whole.size() + " features");
				assertEquals(whole.size(), chunked.size(), what + ": feature count");
				for (int i = 0; i < whole.size(); i++)
					assertSame(whole.get(i), chunked.get(i));
			}
		}
	}

	@Test
	void outputDoesNotDependOnThreadCount() {
		final float[] a = TEXTURE.render(300, 260, 0, 0, 1, 0.02, 9);
		for (final boolean upright : new boolean[] { true, false }) {
			final List<Feature> one = Sift.extract(a, 300, 260, null, params(upright), 1);
			final List<Feature> three = Sift.extract(a, 300, 260, null, params(upright), 3);
			assertEquals(one.size(), three.size());
			for (int i = 0; i < one.size(); i++)
				assertSame(one.get(i), three.get(i));
		}
	}

	@Test
	void regionGivesTheWholeImageFeaturesInItsInterior() {
		final int n = 512;
		final float[] a = TEXTURE.render(n, n, 0, 0, 1, 0.02, 10);
		final ArrayPixelSource src = new ArrayPixelSource(a, n, n);
		final Region roi = new Region(150, 130, 256, 240);
		final SiftParameters p = params(false);
		final List<Feature> whole = Sift.extract(src, p, 2);
		final List<Feature> part = Sift.extract(src, roi, p, 2);
		for (final Feature f : part)
			assertTrue(roi.containsPoint(f.x, f.y), "feature outside the region");
		int inner = 0, found = 0;
		for (final Feature f : whole) {
			// The first octave (sigma < 3.59; the second starts there), away from the region's border by
			// its largest descriptor window.
			if (f.scale > 3.0 || f.x < roi.x + 40 || f.x > roi.x + roi.width - 40 || f.y < roi.y + 40 ||
				f.y > roi.y + roi.height - 40) continue;
			inner++;
			for (final Feature g : part)
				// Positions differ by rounding only (the region's origin is added in another order).
				if (Math.abs(g.x - f.x) < 1e-9 && Math.abs(g.y - f.y) < 1e-9 && g.scale == f.scale &&
					g.orientation == f.orientation)
				{
					assertArrayEquals(f.descriptor, g.descriptor);
					found++;
					break;
				}
		}
		System.out.printf("region: %d whole-image features in the interior, %d found identical%n", inner, found);
		assertTrue(inner > 50);
		assertEquals(inner, found);
	}

	@Test
	void agreesWithBoofCvSift() {
		final float[] a = TEXTURE.render(N, N, 0, 0, 1, 0.01, 11);
		final List<Feature> ours = Sift.extract(a, N, N, null, params(true), 2);
		final List<double[]> boof = BoofSift.detect(a, N, N);
		int near = 0;
		double sx = 0, sy = 0;
		for (final Feature f : ours) {
			double best = Double.MAX_VALUE, bx = 0, by = 0;
			for (final double[] q : boof) {
				final double d = Math.hypot(q[0] - f.x, q[1] - f.y);
				if (d < best) {
					best = d;
					bx = q[0] - f.x;
					by = q[1] - f.y;
				}
			}
			if (best < 1) {
				near++;
				sx += bx;
				sy += by;
			}
		}
		System.out.printf("BoofCV: %d keypoints, ours %d, %d of ours within 1 px of one of BoofCV's, mean offset " +
			"(%.3f, %.3f) px%n", boof.size(), ours.size(), near, sx / near, sy / near);
		final double ratio = (double) boof.size() / ours.size();
		assertTrue(ratio > 0.25 && ratio < 4, "keypoint counts differ by " + ratio);
		assertTrue(near > 0.4 * ours.size(), "keypoints at BoofCV's places: " + near);
		// Same pixel-centre convention: no systematic offset.
		assertEquals(0, sx / near, 0.1);
		assertEquals(0, sy / near, 0.1);
	}

	@Test
	void realEmImageMatchesItsShiftedCrop() {
		final java.nio.file.Path file = java.nio.file.Paths.get("..", "shared", "data", "isbi2012-sstem", "0.png");
		org.junit.jupiter.api.Assumptions.assumeTrue(java.nio.file.Files.isRegularFile(file),
			"../shared/data/isbi2012-sstem/0.png is absent: real-EM check skipped");
		final float[] em = SiftBenchmark.mirrorTiled(file.toString(), 512, 512);
		// Two crops 7 px right and 4 px down of each other, independent noise (sd 2 grey levels).
		final int n = 440, ox = 7, oy = 4;
		final float[] a = new float[n * n], b = new float[n * n];
		final java.util.Random rnd = new java.util.Random(12);
		for (int y = 0; y < n; y++)
			for (int x = 0; x < n; x++) {
				a[y * n + x] = em[(y + oy) * 512 + x + ox] + (float) (rnd.nextGaussian() * 2 / 255);
				b[y * n + x] = em[y * 512 + x] + (float) (rnd.nextGaussian() * 2 / 255);
			}
		final List<Feature> fa = Sift.extract(new ArrayPixelSource(a, n, n, 0, 1), null, params(true), 2);
		final List<Feature> fb = Sift.extract(new ArrayPixelSource(b, n, n, 0, 1), null, params(true), 2);
		final WindowMatcher.Map shift = (x, y) -> new double[] { x + ox, y + oy };
		final List<int[]> pairs = WindowMatcher.match(fa, fb, shift, 10, 200);
		int good = 0;
		double ss = 0;
		for (final double[] e : WindowMatcher.errors(fa, fb, pairs, shift)) {
			final double r = Math.hypot(e[0], e[1]);
			if (r > 2) continue;
			good++;
			ss += r * r;
		}
		System.out.printf("real EM (ISBI 0): %d / %d features, %d matches, %d within 2 px, rms %.3f px%n", fa.size(),
			fb.size(), pairs.size(), good, Math.sqrt(ss / good));
		assertTrue(good > 0.5 * Math.min(fa.size(), fb.size()), "correct matches " + good);
		assertTrue(good > 0.95 * pairs.size(), "wrong matches " + (pairs.size() - good));
		assertTrue(Math.sqrt(ss / good) < 0.3);
	}

	@Test
	void upsamplingAndMaxOctaveSizeBehaveAsDocumented() {
		final float[] a = TEXTURE.render(256, 256, 0, 0, 1, 0.01, 13);
		final SiftParameters plain = params(true), up = params(true), capped = params(true);
		up.upsample = true;
		capped.maxOctaveSize = 200; // the 256 px first octave is skipped, the 128 px second is searched
		final List<Feature> fp = Sift.extract(a, 256, 256, null, plain, 2);
		final List<Feature> fu = Sift.extract(a, 256, 256, null, up, 2);
		final List<Feature> fc = Sift.extract(a, 256, 256, null, capped, 2);
		assertTrue(fu.size() > fp.size(), "upsampling finds more: " + fu.size() + " vs " + fp.size());
		// Upsampled coordinates are still the image's: most plain features reappear at the same place.
		int same = 0;
		for (final Feature f : fp)
			for (final Feature g : fu)
				if (Math.hypot(f.x - g.x, f.y - g.y) < 0.3 && Math.abs(g.scale / f.scale - 1) < 0.15) {
					same++;
					break;
				}
		assertTrue(same > 0.7 * fp.size(), "plain features found again with upsampling: " + same + " / " + fp.size());
		assertTrue(!fc.isEmpty() && fc.size() < fp.size());
		for (final Feature f : fc)
			assertTrue(f.scale > 3.5, "feature of the skipped first octave, scale " + f.scale);
	}

	@Test
	void tinyAndThinImagesGiveNoErrors() {
		for (final int[] size : new int[][] { { 1, 1 }, { 3, 200 }, { 200, 2 }, { 12, 12 } }) {
			final float[] a = TEXTURE.render(size[0], size[1], 0, 0, 1, 0.01, 14);
			final List<Feature> f = Sift.extract(a, size[0], size[1], null, params(false), 2);
			for (final Feature g : f)
				assertTrue(g.x >= -0.5 && g.x < size[0] && g.y >= -0.5 && g.y < size[1]);
		}
	}

	@Test
	void refusesRegionOutsideImageAndBadParameters() {
		final float[] a = new float[64 * 64];
		assertThrows(IllegalArgumentException.class, () -> Sift.extract(a, 64, 64, new Region(10, 10, 60, 20),
			new SiftParameters(), 1));
		final SiftParameters p = new SiftParameters();
		p.steps = 0;
		assertThrows(IllegalArgumentException.class, () -> Sift.extract(a, 64, 64, null, p, 1));
		// A flat image has no features (and no division by zero).
		assertEquals(0, Sift.extract(a, 64, 64, null, new SiftParameters(), 1).size());
	}

	/** Finite features with OpenCV-normed descriptors (all zeros: NaN got inside). */
	private static void assertDescribed(final List<Feature> fs, final String what) {
		for (final Feature f : fs) {
			assertTrue(Double.isFinite(f.x) && Double.isFinite(f.y) && Double.isFinite(f.scale) && Double.isFinite(
				f.orientation), what + ": non-finite feature");
			assertTrue(DescriptorBuilderPropertyTest.hasOpenCvNorm(f.descriptor), what + ": descriptor norm " +
				DescriptorBuilderPropertyTest.norm(f.descriptor) + " at " + f.x + "," + f.y);
		}
	}

	@Test
	void nonFinitePixelsAndDegenerateRangesGiveDescribedFeaturesOnly() {
		final int n = 128;
		final float[] a = TEXTURE.render(n, n, 0, 0, 1, 0.01, 1);
		final float[] masked = a.clone();
		for (int i = 40 * n + 40; i < 40 * n + 50; i++)
			masked[i] = Float.POSITIVE_INFINITY;
		masked[80 * n + 80] = Float.NaN;
		masked[81 * n + 80] = Float.NEGATIVE_INFINITY;
		for (final boolean upright : new boolean[] { true, false }) {
			final List<Feature> f = Sift.extract(new ArrayPixelSource(masked, n, n, 0, 1), params(upright), 1);
			assertTrue(f.size() > 10, "features away from the masked pixels: " + f.size());
			assertDescribed(f, "masked pixels, upright " + upright);
			// a range so narrow that the mapping overflows float: clamped, not infinite
			assertDescribed(Sift.extract(new ArrayPixelSource(a, n, n, 0.5, Math.nextUp(0.5f)), params(upright), 1),
				"range of one ulp, upright " + upright);
			assertDescribed(Sift.extract(new ArrayPixelSource(a, n, n, -Float.MAX_VALUE, Float.MAX_VALUE), params(
				upright), 1), "range of the whole float line, upright " + upright);
		}
	}

	private static void assertSame(final Feature a, final Feature b) {
		assertEquals(a.x, b.x);
		assertEquals(a.y, b.y);
		assertEquals(a.scale, b.scale);
		assertEquals(a.orientation, b.orientation);
		assertArrayEquals(a.descriptor, b.descriptor);
	}

	private static double fraction(final List<Double> d, final boolean below) {
		int n = 0;
		for (final double v : d)
			if (below ? v < 200 : v > 200) n++;
		return (double) n / d.size();
	}

	private static double median(final List<Double> v) {
		final List<Double> s = new ArrayList<>(v);
		java.util.Collections.sort(s);
		return s.isEmpty() ? Double.NaN : s.get(s.size() / 2);
	}
}
