package org.overlaplens.plot;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

import javax.imageio.ImageIO;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.analysis.PairDifferences;
import org.overlaplens.analysis.PatchStatistics;

class PatchStatsFigureTest {

	static List<PatchStatistics.Patch> patches(final int pairs) {
		final SplittableRandom rnd = new SplittableRandom(3);
		final List<PairDifferences> d = new ArrayList<>();
		final String[] names = { "T0T1", "T0T2", "T0T3", "T1T2", "T1T3", "T2T3" };
		for (int p = 0; p < pairs; p++) {
			final int n = 800;
			final double[] x = new double[n], y = new double[n], dx = new double[n], dy = new double[n];
			for (int i = 0; i < n; i++) {
				x[i] = rnd.nextDouble() * 1200;
				y[i] = rnd.nextDouble() * 1200;
				dx[i] = 4.6 - 0.006 * x[i] + (p - 2) + 0.8 * (rnd.nextDouble() - 0.5);
				dy[i] = 0.001 * y[i] - 0.5 * p + 0.8 * (rnd.nextDouble() - 0.5);
			}
			d.add(new PairDifferences(names[p], x, y, dx, dy));
		}
		return PatchStatistics.compute(d, 1200, 1200, 4);
	}

	@Test
	void sixPanelsWithDotsAndOrangeBars(@TempDir final Path dir) throws Exception {
		final BufferedImage img = PatchStatsFigure.render(patches(6), "16 patches of 300 x 300 px, w = 59, t = 200");
		assertTrue(img.getWidth() > 900 && img.getHeight() > 1100, img.getWidth() + "x" + img.getHeight());
		// every panel has both colours: split the image into the 2 x 3 grid of panels
		final int cw = (img.getWidth() - 10) / 2, ch = (img.getHeight() - 34) / 3;
		for (int r = 0; r < 3; r++)
			for (int c = 0; c < 2; c++) {
				final int dots = Pixels.countIn(img, PatchStatsFigure.DOT, 30, c * cw, r * ch, (c + 1) * cw, (r + 1) * ch);
				final int bars = Pixels.countIn(img, PatchStatsFigure.BAR, 30, c * cw, r * ch, (c + 1) * cw, (r + 1) * ch);
				assertTrue(dots > 16 * 20 && bars > 16 * 20, "panel " + r + "," + c + ": " + dots + " dot and " + bars +
					" bar pixels");
			}
		final Path png = dir.resolve("patch_stats.png");
		java.nio.file.Files.write(png, Png.encode(PatchStatsFigure.render(patches(6), null)));
		final BufferedImage back = ImageIO.read(png.toFile());
		assertNotNull(back);
	}

	@Test
	void panelTitlesFollowTheReport() {
		assertEquals("T0 and T1", PatchStatsFigure.title("T0T1"));
		assertEquals("T12 and T3", PatchStatsFigure.title("T12T3"));
		assertEquals("left/right", PatchStatsFigure.title("left/right"));
	}

	/** The estimate names its panels by the tiles' titles: a given title replaces "T0 and T1" in the panel's head. */
	@Test
	void givenPanelTitlesAreDrawn() {
		final List<PatchStatistics.Patch> p = patches(1);
		final BufferedImage plain = PatchStatsFigure.render(p, null), named = PatchStatsFigure.render(p, null, java.util
			.Collections.singletonMap(p.get(0).pair, "tile_r0_c0 (oid 5) and tile_r0_c1 (oid 6)"));
		int differ = 0;
		for (int y = 0; y < 40; y++) for (int x = 0; x < plain.getWidth(); x++) if (plain.getRGB(x, y) != named.getRGB(x, y))
			differ++;
		assertTrue(differ > 100, differ + " pixels of the title row differ");
	}

	@Test
	void aPairWithoutMatchesStillGetsItsPanel() {
		final List<PatchStatistics.Patch> p = PatchStatistics.compute(java.util.Collections.singletonList(
			new PairDifferences("T0T1", new double[0], new double[0], new double[0], new double[0])), 100, 100, 4);
		final BufferedImage img = PatchStatsFigure.render(p, null);
		assertEquals(0, Pixels.count(img, PatchStatsFigure.BAR, 30));
	}
}
