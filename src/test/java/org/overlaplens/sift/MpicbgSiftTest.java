package org.overlaplens.sift;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.net.URL;
import java.net.URLClassLoader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.List;
import java.util.concurrent.Callable;

import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.overlaplens.OverlapLensException;

/**
 * mpicbg's SIFT through {@link MpicbgSift}: absent from the build (it refuses in one line), and present through
 * ../shared/trakem2/jars/mpicbg.jar in a separate class loader (the thread's context loader, as a plugin loader
 * would be), the plugin's own classes resolved from the parent.
 */
public class MpicbgSiftTest {

	public static final Path JAR = Paths.get("..", "shared", "trakem2", "jars", "mpicbg.jar");

	/** Runs body with mpicbg.jar visible through the context class loader; skips when the jar is absent. */
	public static <T> T withMpicbg(final Callable<T> body) throws Exception {
		Assumptions.assumeTrue(Files.isRegularFile(JAR), "skipped: " + JAR + " is absent (../shared/trakem2)");
		final Thread t = Thread.currentThread();
		final ClassLoader before = t.getContextClassLoader();
		try (URLClassLoader l = new URLClassLoader(new URL[] { JAR.toUri().toURL() }, MpicbgSift.class
			.getClassLoader()))
		{
			t.setContextClassLoader(l);
			return body.call();
		}
		finally {
			t.setContextClassLoader(before);
		}
	}

	@Test
	void refusesInOneLineWithoutMpicbg() {
		assertFalse(MpicbgSift.available(), "the build must not see mpicbg (it is not on Maven Central)");
		final SiftParameters p = new SiftParameters();
		p.features = FeatureSource.MPICBG;
		final float[] img = new float[64 * 64];
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> Sift.extract(img, 64, 64, null, p,
			1));
		assertEquals(OverlapLensException.Kind.BAD_OPTION, e.kind());
		assertTrue(e.getMessage().startsWith("--features mpicbg: mpicbg is not on the classpath (it ships with Fiji"), e
			.getMessage());
		assertFalse(e.getMessage().contains("\n"), "one line");
	}

	/** An image and the same texture shifted by a sub-pixel amount: the matches recover the shift. */
	@Test
	void findsFeaturesThatLocaliseAShift() throws Exception {
		final int w = 400, h = 300;
		final SyntheticTexture tex = SyntheticTexture.random(3, w, h, 2);
		final double dx = 2.37, dy = -1.62;
		final float[] a = tex.render(w, h, 0, 0, 1, 0.01, 1), b = tex.render(w, h, dx, dy, 1, 0.01, 2);
		final SiftParameters p = new SiftParameters();
		p.features = FeatureSource.MPICBG;
		final List<Feature> fa = withMpicbg(() -> Sift.extract(a, w, h, null, p, 1));
		final List<Feature> fb = withMpicbg(() -> Sift.extract(b, w, h, null, p, 1));
		assertTrue(fa.size() > 100, fa.size() + " features");
		for (final Feature f : fa) {
			assertEquals(128, f.descriptor.length);
			assertTrue(f.x >= 0 && f.x < w && f.y >= 0 && f.y < h && f.scale > 1, f.x + "," + f.y + " s " + f.scale);
		}
		final WindowMatcher.Map shift = (x, y) -> new double[] { x + dx, y + dy };
		final List<int[]> pairs = WindowMatcher.match(fa, fb, shift, 10, 200);
		assertTrue(pairs.size() > fa.size() / 3, pairs.size() + " matches of " + fa.size());
		int close = 0;
		double sx = 0, sy = 0;
		for (final double[] e : WindowMatcher.errors(fa, fb, pairs, shift))
			if (Math.hypot(e[0], e[1]) < 1) {
				close++;
				sx += e[0];
				sy += e[1];
			}
		assertTrue(close > 0.9 * pairs.size(), close + " of " + pairs.size() + " within 1 px");
		// the same convention as ours (pixel centre (0,0) at (0,0)): no bias in the recovered shift
		assertEquals(0, sx / close, 0.05);
		assertEquals(0, sy / close, 0.05);
	}

	/** A region's features lie in the region, in the whole image's coordinates, sorted as ours are. */
	@Test
	void regionFeaturesAreInImageCoordinates() throws Exception {
		final int w = 500, h = 260;
		final float[] img = SyntheticTexture.random(5, w, h, 2).render(w, h, 0, 0, 1, 0.01, 1);
		final SiftParameters p = new SiftParameters();
		p.features = FeatureSource.MPICBG;
		final Region roi = new Region(300, 40, 180, 200);
		final List<Feature> whole = withMpicbg(() -> Sift.extract(img, w, h, null, p, 1));
		final List<Feature> part = withMpicbg(() -> Sift.extract(img, w, h, roi, p, 2));
		assertFalse(part.isEmpty());
		for (final Feature f : part) assertTrue(roi.containsPoint(f.x, f.y), f.x + "," + f.y);
		for (int i = 1; i < part.size(); i++)
			assertTrue(FeatureOrder.INSTANCE.compare(part.get(i - 1), part.get(i)) <= 0, "sorted");
		// most of the region's features are the whole image's (the crop's margin keeps the filters' support)
		int same = 0;
		for (final Feature f : part)
			for (final Feature g : whole)
				if (Math.abs(f.x - g.x) < 0.05 && Math.abs(f.y - g.y) < 0.05) {
					same++;
					break;
				}
		assertTrue(same > 0.7 * part.size(), same + " of " + part.size());
	}

	@Test
	void descriptorsComeInOpenCvUnits() {
		final float[] d = new float[128];
		d[0] = 0.2f;
		d[1] = 0.05f;
		d[2] = 0.05f;
		final byte[] u = MpicbgSift.openCvUnits(d);
		// unit length: (0.2, 0.05, 0.05) / 0.212 -> 0.943 clipped to 0.2, 0.236 -> 0.2 (clipped); then unit length
		// again: (0.2, 0.2, 0.2) / 0.346 * 512 = 295.6 each, saturated to 255
		assertEquals(255, u[0] & 0xff);
		assertEquals(255, u[1] & 0xff);
		final float[] e = new float[128];
		for (int i = 0; i < 64; i++) e[i] = 0.1f;
		final byte[] v = MpicbgSift.openCvUnits(e);
		assertEquals(64, v[0] & 0xff, "1/8 of unit length in 64 equal bins, times 512");
		assertEquals(0, v[100]);
		assertEquals(0, MpicbgSift.openCvUnits(new float[128])[5]);
	}
}
