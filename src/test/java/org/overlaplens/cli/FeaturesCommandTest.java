package org.overlaplens.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.sift.Feature;
import org.overlaplens.io.FeaturesCsv;

import ij.ImagePlus;
import ij.io.FileSaver;
import ij.process.ByteProcessor;

class FeaturesCommandTest {

	@TempDir
	Path dir;

	private Path image() {
		final ByteProcessor bp = new ByteProcessor(160, 120);
		final java.util.SplittableRandom rnd = new java.util.SplittableRandom(3);
		for (int b = 0; b < 150; b++) {
			final int cx = rnd.nextInt(160), cy = rnd.nextInt(120), r = 2 + rnd.nextInt(5);
			bp.setValue(rnd.nextInt(256));
			bp.fillOval(cx - r, cy - r, 2 * r, 2 * r);
		}
		final Path file = dir.resolve("tile.tif");
		assertTrue(new FileSaver(new ImagePlus("t", bp)).saveAsTiff(file.toString()));
		return file;
	}

	private int run(final StringWriter out, final StringWriter err, final String... args) {
		return Main.run(args, new PrintWriter(out), new PrintWriter(err));
	}

	@Test
	void writesFeaturesInsideTheRegion() throws Exception {
		final Path img = image();
		final byte[] before = Files.readAllBytes(img);
		final Path csv = dir.resolve("out/f.csv");
		final StringWriter out = new StringWriter(), err = new StringWriter();
		assertEquals(0, run(out, err, "features", img.toString(), "--roi", "20,10,100,90", "--threads", "2", "--out",
			csv.toString()), err.toString());
		final List<Feature> f = FeaturesCsv.read(csv);
		assertFalse(f.isEmpty());
		for (final Feature g : f)
			assertTrue(g.x >= 19.5 && g.x < 119.5 && g.y >= 9.5 && g.y < 99.5, "outside the region: " + g.x + "," + g.y);
		assertTrue(out.toString().contains(f.size() + " features"));
		assertTrue(java.util.Arrays.equals(before, Files.readAllBytes(img)), "input modified");
		// an existing FEATURES.csv is replaced only with --force
		final byte[] first = Files.readAllBytes(csv);
		assertEquals(1, run(out, err, "features", img.toString(), "--no-upright", "--out", csv.toString()));
		assertTrue(err.toString().contains("exists already") && err.toString().contains("--force"), err.toString());
		assertTrue(java.util.Arrays.equals(first, Files.readAllBytes(csv)), "refused run changed the file");
		// Upright off: orientations are not all 0.
		assertEquals(0, run(out, err, "features", img.toString(), "--no-upright", "--force", "--out", csv.toString()));
		assertTrue(FeaturesCsv.read(csv).stream().anyMatch(g -> g.orientation != 0));
	}

	/** --upright is on by default: --upright keeps it on, --no-upright turns it off (a negatable flag of the model). */
	@Test
	void uprightIsOnUnlessNoUpright() {
		for (final String[] a : new String[][] { { "i.tif", "--out", "f.csv" }, { "i.tif", "--out", "f.csv", "--upright" },
			{ "i.tif", "--out", "f.csv", "--no-upright" } })
		{
			final FeaturesCommand c = new FeaturesCommand();
			new picocli.CommandLine(c).parseArgs(a);
			assertEquals(a.length < 4 || a[3].equals("--upright"), c.given.into(new org.overlaplens.pipeline
				.FeaturesPipeline.Options()).sift.upright, String.join(" ", a));
		}
	}

	@Test
	void badInputIsOneLineAndExitOne() {
		final Path img = image();
		final StringWriter out = new StringWriter(), err = new StringWriter();
		assertEquals(1, run(out, err, "features", img.toString(), "--roi", "100,100,200,20", "--out",
			dir.resolve("f.csv").toString()));
		assertTrue(err.toString().contains("not inside"), err.toString());
		assertEquals(1, err.toString().trim().split("\n").length);
		final StringWriter err2 = new StringWriter();
		assertEquals(1, run(out, err2, "features", img.toString(), "--roi", "1,2,3", "--out", "x.csv"));
		assertTrue(err2.toString().contains("X,Y,W,H"), err2.toString());
		final StringWriter err3 = new StringWriter();
		assertEquals(1, run(out, err3, "features", dir.resolve("missing.tif").toString(), "--out", "x.csv"));
		assertTrue(err3.toString().contains("missing.tif"), err3.toString());
	}

	/** --features mpicbg: refused in one line without mpicbg; with it (../shared's jar), mpicbg's features. */
	@Test
	void featuresMpicbg() throws Exception {
		final Path img = image(), csv = dir.resolve("m.csv");
		final StringWriter out = new StringWriter(), err = new StringWriter();
		assertEquals(1, run(out, err, "features", img.toString(), "--features", "mpicbg", "--out", csv.toString()));
		assertTrue(err.toString().contains("--features mpicbg: mpicbg is not on the classpath"), err.toString());
		assertEquals(1, err.toString().trim().split("\n").length, err.toString());
		assertFalse(Files.exists(csv));
		final StringWriter err2 = new StringWriter();
		assertEquals(0, (int) org.overlaplens.sift.MpicbgSiftTest.withMpicbg(() -> run(out, err2, "features", img
			.toString(), "--features", "mpicbg", "--out", csv.toString())), err2.toString());
		final List<Feature> f = FeaturesCsv.read(csv);
		assertFalse(f.isEmpty());
		// mpicbg always assigns orientations (ours are upright by default)
		assertTrue(f.stream().anyMatch(g -> g.orientation != 0));
	}
}
