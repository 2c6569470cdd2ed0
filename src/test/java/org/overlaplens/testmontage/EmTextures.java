package org.overlaplens.testmontage;

import java.io.IOException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Random;

import ij.IJ;
import ij.ImagePlus;

/**
 * Source images of the test specimen, each normalised to zero mean and unit variance: the real ssTEM
 * images of ../shared/data/isbi2012-sstem (five 512 x 512 8-bit PNGs), or, where that folder is absent
 * (a user's clone), a procedural stand-in (cell outlines as dark rings on a grainy background) so the
 * tests that do not need real texture still run.
 */
final class EmTextures {

	/** The real EM images, relative to the worktree (tests run in the project root). */
	static final Path ISBI = Paths.get("..", "shared", "data", "isbi2012-sstem");

	final List<float[]> images;
	final int size;
	final boolean real;

	EmTextures(final List<float[]> images, final int size, final boolean real) {
		this.images = images;
		this.size = size;
		this.real = real;
	}

	static boolean realAvailable() {
		return Files.isDirectory(ISBI);
	}

	/** The real images if present, else the procedural ones. */
	static EmTextures best() {
		return realAvailable() ? real() : procedural(512, 5, 17);
	}

	/** The five ISBI images; throws when the folder is absent (callers check {@link #realAvailable()}). */
	static EmTextures real() {
		final List<Path> files = new ArrayList<>();
		try (DirectoryStream<Path> ds = Files.newDirectoryStream(ISBI, "*.png")) {
			for (final Path p : ds) files.add(p);
		}
		catch (final IOException e) {
			throw new IllegalStateException("cannot list " + ISBI, e);
		}
		Collections.sort(files);
		final List<float[]> images = new ArrayList<>();
		int size = -1;
		for (final Path p : files) {
			final ImagePlus imp = IJ.openImage(p.toString());
			if (imp == null) throw new IllegalStateException("cannot read " + p);
			if (imp.getWidth() != imp.getHeight() || (size >= 0 && imp.getWidth() != size))
				throw new IllegalStateException(p + " is not square or differs in size from the others");
			size = imp.getWidth();
			images.add(normalised((float[]) imp.getProcessor().convertToFloatProcessor().getPixels()));
		}
		if (images.isEmpty()) throw new IllegalStateException("no PNG images in " + ISBI);
		return new EmTextures(images, size, true);
	}

	/**
	 * {@code count} procedural images of size x size px: smooth grain, dark cell outlines (rings of random
	 * radius and thickness) and dark vesicles (filled discs), as a crude stand-in for a section of tissue.
	 */
	static EmTextures procedural(final int size, final int count, final long seed) {
		final Random random = new Random(seed);
		final List<float[]> images = new ArrayList<>();
		for (int n = 0; n < count; n++) {
			float[] img = new float[size * size];
			for (int i = 0; i < img.length; i++) img[i] = (float) (0.25 * random.nextGaussian());
			img = smoothed(smoothed(img, size), size);
			for (int c = 0; c < size * size / 700; c++) {
				final boolean vesicle = random.nextInt(3) == 0;
				final double cx = random.nextDouble() * size, cy = random.nextDouble() * size;
				final double rad = vesicle ? 2 + 5 * random.nextDouble() : 6 + random.nextDouble() * 40;
				final double thick = vesicle ? 1 : 1.2 + random.nextDouble() * 2;
				final int r = (int) Math.ceil(rad + 3 * thick);
				for (int y = (int) cy - r; y <= cy + r; y++) for (int x = (int) cx - r; x <= cx + r; x++) {
					if (x < 0 || y < 0 || x >= size || y >= size) continue;
					final double d = (Math.hypot(x - cx, y - cy) - rad) / thick;
					img[y * size + x] -= (float) (vesicle ? 0.8 / (1 + Math.exp(2 * d)) : Math.exp(-0.5 * d * d));
				}
			}
			images.add(normalised(img));
		}
		return new EmTextures(images, size, false);
	}

	/** 3 x 3 box filter (edges clamped). */
	private static float[] smoothed(final float[] v, final int size) {
		final float[] out = new float[v.length];
		for (int y = 0; y < size; y++) for (int x = 0; x < size; x++) {
			double s = 0;
			for (int j = -1; j <= 1; j++) for (int i = -1; i <= 1; i++)
				s += v[Math.min(size - 1, Math.max(0, y + j)) * size + Math.min(size - 1, Math.max(0, x + i))];
			out[y * size + x] = (float) (s / 9);
		}
		return out;
	}

	private static float[] normalised(final float[] v) {
		double sum = 0, sum2 = 0;
		for (final float f : v) sum += f;
		final double mean = sum / v.length;
		for (final float f : v) sum2 += (f - mean) * (f - mean);
		final double sd = Math.sqrt(sum2 / v.length);
		final float[] out = new float[v.length];
		for (int i = 0; i < v.length; i++) out[i] = (float) ((v[i] - mean) / (sd > 0 ? sd : 1));
		return out;
	}
}
