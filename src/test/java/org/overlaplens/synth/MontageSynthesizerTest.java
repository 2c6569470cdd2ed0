package org.overlaplens.synth;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;
import org.overlaplens.model.RadialDivisionModel;

import boofcv.abst.feature.detdesc.DetectDescribePoint;
import boofcv.factory.feature.detdesc.FactoryDetectDescribe;
import boofcv.struct.feature.TupleDesc_F64;
import boofcv.struct.image.GrayF32;

class MontageSynthesizerTest {

	static final int TILE = 320;
	/** Strong distortion for a small tile: about 6 px shift at the corners. */
	static final RadialDivisionModel MODEL = RadialDivisionModel.exact(TILE, TILE, 2.5e-7, 0.53 * TILE, 0.46 *
		TILE);

	static MontageGeometry.Tile tile(final MontageGeometry g, final int i) {
		return g.tiles().get(i);
	}

	@Test
	void pixelHoldsTheSpecimenAtOffsetPlusUndistortedPosition() {
		final Specimen specimen = new Specimen(3);
		final MontageSynthesizer s = new MontageSynthesizer(specimen, MODEL, TILE, 0, 16, 1, 3);
		final MontageGeometry g = MontageGeometry.grid(TILE, 2, 2, 3);
		final MontageGeometry.Tile t = tile(g, 3);
		final short[] px = s.renderTile(t, 1);
		final Specimen.Sampler sampler = specimen.sampler();
		final SplittableRandom random = new SplittableRandom(11);
		final double[] p = new double[2];
		double right = 0, wrong = 0;
		int n = 0;
		for (int i = 0; i < 400; i++) {
			final int x = random.nextInt(TILE), y = random.nextInt(TILE);
			final int value = px[y * TILE + x] & 0xFFFF;
			MODEL.apply(x, y, p);
			final double expected = 65535 * sampler.value(t.x + p[0], t.y + p[1]);
			assertEquals(expected, value, 0.51, "pixel " + x + "," + y);
			// the opposite direction (the inverse of eq. 1-2) must not fit where the distortion is large
			if (Math.hypot(x - MODEL.xc(), y - MODEL.yc()) > 0.35 * TILE) {
				MODEL.inverse(x, y, p);
				wrong += Math.abs(65535 * sampler.value(t.x + p[0], t.y + p[1]) - value);
				right += Math.abs(expected - value);
				n++;
			}
		}
		assertTrue(n > 50);
		assertTrue(wrong / n > 1000, "the inverse direction should disagree: mean " + wrong / n);
		assertTrue(right / n < 0.5);
	}

	@Test
	void overlappingTilesAgreeOnlyThroughTheModelAndOffsets() {
		final double noise = 0.01;
		final Specimen specimen = new Specimen(5);
		final MontageSynthesizer s = new MontageSynthesizer(specimen, MODEL, TILE, noise, 16, 1, 5);
		final MontageGeometry g = MontageGeometry.grid(TILE, 2, 2, 5);
		for (final int[] pair : new int[][] { { 0, 1 }, { 0, 2 }, { 1, 3 }, { 0, 3 } }) {
			final MontageGeometry.Tile a = tile(g, pair[0]), b = tile(g, pair[1]);
			final short[] pa = s.renderTile(a, 2), pb = s.renderTile(b, 2);
			final double[] w = new double[2], q = new double[2];
			double withModel = 0, without = 0;
			int n = 0;
			for (int y = 0; y < TILE; y += 2) for (int x = 0; x < TILE; x += 2) {
				// A's pixel in the world, then back into B's raw pixels through B's offset and the inverse model
				MODEL.apply(x, y, w);
				MODEL.inverse(w[0] + a.x - b.x, w[1] + a.y - b.y, q);
				final double xb0 = x + a.x - b.x, yb0 = y + a.y - b.y; // the same with no distortion
				if (!inside(q[0], q[1]) || !inside(xb0, yb0)) continue;
				final double va = (pa[y * TILE + x] & 0xFFFF) / 65535.0;
				withModel += sq(va - bilinear(pb, q[0], q[1]));
				without += sq(va - bilinear(pb, xb0, yb0));
				n++;
			}
			assertTrue(n > 200, "overlap of " + Arrays.toString(pair) + " has " + n + " samples");
			final double rmsWith = Math.sqrt(withModel / n), rmsWithout = Math.sqrt(without / n);
			// two independent noises (sd 0.01 each) plus a little interpolation error
			assertTrue(rmsWith < 2 * noise, "with the model: rms " + rmsWith);
			assertTrue(rmsWithout > 3 * rmsWith, "without the model: rms " + rmsWithout + " vs " + rmsWith);
		}
	}

	@Test
	void sameSeedGivesTheSameTileForAnyThreadCount() {
		final Specimen specimen = new Specimen(9);
		final MontageGeometry g = MontageGeometry.grid(TILE, 2, 2, 9);
		final MontageSynthesizer s = new MontageSynthesizer(specimen, MODEL, TILE, 0.03, 8, 2, 9);
		final short[] one = s.renderTile(tile(g, 1), 1);
		assertArrayEquals(one, s.renderTile(tile(g, 1), 2));
		assertArrayEquals(one, s.renderTile(tile(g, 1), 3));
		assertArrayEquals(one, new MontageSynthesizer(new Specimen(9), MODEL, TILE, 0.03, 8, 2, 9).renderTile(tile(g, 1), 2));
		final short[] other = new MontageSynthesizer(specimen, MODEL, TILE, 0.03, 8, 2, 10).renderTile(tile(g, 1), 2);
		assertFalse(Arrays.equals(one, other), "another noise seed must change the tile");
		for (final short v : one) assertTrue(v >= 0 && v <= 255);
	}

	@Test
	void noiseHasTheRequestedSpreadAndIsIndependentPerTile() {
		final Specimen specimen = new Specimen(2);
		final MontageGeometry g = MontageGeometry.grid(TILE, 2, 2, 2);
		final RadialDivisionModel none = RadialDivisionModel.exact(TILE, TILE, 0, 0, 0);
		final short[] clean = new MontageSynthesizer(specimen, none, TILE, 0, 16, 1, 2).renderTile(tile(g, 0), 2);
		final MontageSynthesizer noisy = new MontageSynthesizer(specimen, none, TILE, 0.02, 16, 1, 2);
		final short[] n0 = noisy.renderTile(tile(g, 0), 2);
		// the same place seen by another tile index: same specimen, own noise
		final short[] n1 = noisy.renderTile(new MontageGeometry.Tile(1, 0, 1, tile(g, 0).x, tile(g, 0).y), 2);
		double s2 = 0, cross = 0;
		for (int i = 0; i < clean.length; i++) {
			final double e0 = (n0[i] & 0xFFFF) - (clean[i] & 0xFFFF), e1 = (n1[i] & 0xFFFF) - (clean[i] & 0xFFFF);
			s2 += e0 * e0;
			cross += e0 * e1;
		}
		final double sd = Math.sqrt(s2 / clean.length) / 65535;
		assertEquals(0.02, sd, 0.002);
		assertEquals(0, cross / s2, 0.02, "noise of two exposures must be uncorrelated");
	}

	/**
	 * The specimen must give SIFT plenty of distinctive features in an overlap (the whole method relies on
	 * it): BoofCV's SIFT on the T0/T1 overlap of 1024 px tiles with the default distortion and noise,
	 * matched by descriptor (ratio test) inside a 15 px window; most matches must land where the true
	 * model and offsets put them.
	 */
	@Test
	void siftFindsManyTrueMatchesInTheOverlap() {
		final int tile = 1024;
		final double k = 2e-11 * Math.pow(12288.0 / tile, 2);
		final RadialDivisionModel model = RadialDivisionModel.exact(tile, tile, k, 0.52 * tile, 0.48 * tile);
		final MontageGeometry g = MontageGeometry.grid(tile, 2, 2, 1);
		final MontageSynthesizer s = new MontageSynthesizer(new Specimen(1), model, tile, 0.02, 8, 1, 1);
		final MontageGeometry.Tile a = tile(g, 0), b = tile(g, 1);
		final short[] pa = s.renderTile(a, 2), pb = s.renderTile(b, 2);
		final int x0 = (int) Math.floor(b.x - a.x) - 10, w = tile - x0;
		final GrayF32 ia = new GrayF32(w, tile), ib = new GrayF32(w, tile);
		for (int y = 0; y < tile; y++) for (int x = 0; x < w; x++) {
			ia.set(x, y, pa[y * tile + x0 + x]);
			ib.set(x, y, pb[y * tile + x]);
		}
		final DetectDescribePoint<GrayF32, TupleDesc_F64> sift = FactoryDetectDescribe.sift(null, GrayF32.class);
		sift.detect(ia);
		final int na = sift.getNumberOfFeatures();
		final double[][] fa = new double[na][];
		final double[][] da = new double[na][];
		for (int i = 0; i < na; i++) {
			fa[i] = new double[] { sift.getLocation(i).x + x0, sift.getLocation(i).y };
			da[i] = sift.getDescription(i).data.clone();
		}
		sift.detect(ib);
		final int nb = sift.getNumberOfFeatures();
		assertTrue(na > 500 && nb > 500, "features per strip " + na + ", " + nb);
		final double[] p = new double[2], q = new double[2];
		int matches = 0, right = 0;
		for (int i = 0; i < na; i++) {
			final double px = fa[i][0] + a.x - b.x, py = fa[i][1] + a.y - b.y;
			double best = Double.MAX_VALUE, second = Double.MAX_VALUE;
			int bj = -1;
			for (int j = 0; j < nb; j++) {
				final double bx = sift.getLocation(j).x, by = sift.getLocation(j).y;
				if (Math.abs(bx - px) > 15 || Math.abs(by - py) > 15) continue;
				final double[] db = sift.getDescription(j).data;
				double d = 0;
				for (int t = 0; t < db.length; t++) d += sq(da[i][t] - db[t]);
				if (d < best) {
					second = best;
					best = d;
					bj = j;
				}
				else if (d < second) second = d;
			}
			if (bj < 0 || best > 0.64 * second) continue;
			matches++;
			model.apply(fa[i][0], fa[i][1], p);
			model.inverse(p[0] + a.x - b.x, p[1] + a.y - b.y, q);
			if (Math.hypot(sift.getLocation(bj).x - q[0], sift.getLocation(bj).y - q[1]) < 1.5) right++;
		}
		assertTrue(matches > 350, matches + " matches");
		assertTrue(right > 0.75 * matches, right + " of " + matches + " matches within 1.5 px of the truth");
	}

	static boolean inside(final double x, final double y) {
		return x >= 0 && y >= 0 && x <= TILE - 1.001 && y <= TILE - 1.001;
	}

	static double bilinear(final short[] px, final double x, final double y) {
		final int ix = (int) x, iy = (int) y;
		final double fx = x - ix, fy = y - iy;
		final double a = px[iy * TILE + ix] & 0xFFFF, b = px[iy * TILE + ix + 1] & 0xFFFF;
		final double c = px[(iy + 1) * TILE + ix] & 0xFFFF, d = px[(iy + 1) * TILE + ix + 1] & 0xFFFF;
		return ((a + (b - a) * fx) * (1 - fy) + (c + (d - c) * fx) * fy) / 65535.0;
	}

	static double sq(final double v) {
		return v * v;
	}
}
