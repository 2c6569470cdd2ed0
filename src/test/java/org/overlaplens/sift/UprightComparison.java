package org.overlaplens.sift;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

/**
 * Measures matches with and without {@link SiftParameters#upright} on two renderings of one synthetic
 * specimen (known sub-pixel shift, independent noise), by the report's rule (window, descriptor
 * distance below 200). A benchmark main (the numbers chose the default), not a test.
 */
public final class UprightComparison {
	public static void main(String[] a0) {
		SyntheticTexture T = SyntheticTexture.random(43, 2000, 2000);
		int N = 1024; double DX = 3.37, DY = -1.62;
		for (double noise : new double[] {0.01, 0.03}) for (int win : new int[] {10, 29}) for (boolean up : new boolean[] {true, false}) {
		float[] a = T.render(N, N, 0, 0, 1, noise, 1), b = T.render(N, N, DX, DY, 1, noise, 2);
		SiftParameters p = new SiftParameters(); p.upright = up;
		long t = System.nanoTime();
		List<Feature> fa = Sift.extract(a, N, N, null, p, 1);
		double sec = (System.nanoTime() - t) * 1e-9;
		List<Feature> fb = Sift.extract(b, N, N, null, p, 1);
		WindowMatcher.Map m = (x, y) -> new double[] { x + DX, y + DY };
		List<int[]> pairs = WindowMatcher.match(fa, fb, m, win, 200);
		double[][] e = WindowMatcher.errors(fa, fb, pairs, m);
		int good = 0, bad = 0; Set<String> loc = new HashSet<>(); double ss = 0;
		for (int k = 0; k < e.length; k++) { double r = Math.hypot(e[k][0], e[k][1]);
			if (r > 2) { bad++; continue; } good++; ss += r*r; Feature f = fa.get(pairs.get(k)[0]); loc.add(f.x + "," + f.y); }
		System.out.printf("noise %.2f window %d upright %s: features %d/%d (%.2f s), matches %d, correct %d (distinct points %d), wrong %d, rms %.3f%n",
			noise, win, up, fa.size(), fb.size(), sec, pairs.size(), good, loc.size(), bad, Math.sqrt(ss/good));
		}
	}
}
