package org.overlaplens.synth;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import java.util.SplittableRandom;

import org.junit.jupiter.api.Test;
import org.overlaplens.model.DivisionModel;

class MontageSynthesizerTest {

	static final int TILE = 320;
	/** Strong distortion for a small tile: about 6 px shift at the corners. */
	static final DivisionModel MODEL = new DivisionModel(2.5e-7, 0.53 * TILE, 0.46 * TILE);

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
			if (Math.hypot(x - MODEL.xc, y - MODEL.yc) > 0.35 * TILE) {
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
		final DivisionModel none = new DivisionModel(0, 0, 0);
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
