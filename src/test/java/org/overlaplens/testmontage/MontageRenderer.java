package org.overlaplens.testmontage;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Random;

import ij.IJ;
import ij.ImagePlus;
import ij.process.ByteProcessor;
import ij.process.ImageProcessor;
import ij.process.ShortProcessor;

import org.overlaplens.model.PointMap;

/**
 * A second montage renderer, independent of the synth package (issue 13: every montage the tests knew came
 * from synth, and the first one from elsewhere crashed SIFT). Its own specimen ({@link MosaicSpecimen}:
 * real EM images cross-faded into a seamless plane), interpolation (Keys bicubic), placement
 * ({@link MontagePlan}), noise (java.util.Random Gaussians, plus a per-tile exposure change), TIFF writer
 * (ImageJ's) and project writer ({@link ProjectXml}).
 * <p>
 * Geometry, the same convention as synth's truth.json so results compare: tile pixel x_d (pixel centres
 * at integer coordinates) shows the specimen at offset + x_u(x_d), with the report's division model,
 * eq. (1)-(2), x_u = c + (x_d - c) / (1 + K r^2), r = |x_d - c|. Evaluated here from the formula, not
 * through the project's RadialDivisionModel, so a sign slip there would show.
 */
final class MontageRenderer {

	/** What to render; the defaults give a 2x2 montage of 1024 px, 8-bit, offsets exact. */
	static final class Options {
		int tileWidth = 1024, tileHeight = 1024, columns = 2, rows = 2;
		/** Overlap as a fraction of the tile, and the grid's irregularity in px. */
		double overlap = 0.1, jitter = 6;
		/** K in px^-2; NaN: {@link #reportK}. Centre in tile pixels; NaN: (0.53, 0.46) x tile. */
		double k = Double.NaN, centerX = Double.NaN, centerY = Double.NaN;
		/**
		 * Any other lens (issue 15: real calibrations' fields): x_u of tile pixel x_d, replacing the division
		 * model (k and the centre are then unused, and {@link RenderedMontage}'s k is NaN).
		 */
		PointMap field;
		/** Gaussian noise sd as a fraction of the grey range, and the per-tile gain/bias change. */
		double noise = 0.02, exposure = 0.03;
		/** Length of the error of each written offset (px; the first tile is written exactly). */
		double offsetError = 0;
		int bitDepth = 8;
		long seed = 1;
		/** The specimen's source images; null: {@link EmTextures#best()}. */
		EmTextures textures;
		/** Defects of the specimen (seen by every tile), in world pixels relative to the first tile's true position. */
		List<MosaicSpecimen.Defect> worldDefects = new ArrayList<>();
		/** Defects of one tile's image only (a beam shadow, a saturated spot), in its pixels. */
		Map<Integer, List<MosaicSpecimen.Defect>> tileDefects = new HashMap<>();
		/** duplicateOf[j] = i < j: tile j's image is tile i's (a copy; or the same file with sameFile). */
		int[] duplicateOf;
		boolean duplicateSameFile;
	}

	/** K with the report's relative distortion (2e-11 px^-2 at 12288 px; about 13 px at the corners there). */
	static double reportK(final int tileWidth, final int tileHeight) {
		final double s = 12288.0 / Math.max(tileWidth, tileHeight);
		return 2e-11 * s * s;
	}

	/** 8-bit grey range, and the 16-bit camera's (a display range inside 0..65535, as real cameras give). */
	static final double LOW16 = 2000, HIGH16 = 60000;

	private MontageRenderer() {}

	static RenderedMontage render(final Options o, final Path dir) throws IOException {
		if (o.bitDepth != 8 && o.bitDepth != 16) throw new IllegalArgumentException("bit depth must be 8 or 16");
		final int w = o.tileWidth, h = o.tileHeight;
		final double k = Double.isNaN(o.k) ? reportK(w, h) : o.k;
		final double cx = Double.isNaN(o.centerX) ? 0.53 * w : o.centerX, cy = Double.isNaN(o.centerY) ? 0.46 * h
			: o.centerY;
		final PointMap lens = o.field != null ? o.field : (x, y, out) -> {
			final double[] u = undistort(k, cx, cy, x, y);
			out[0] = u[0];
			out[1] = u[1];
		};
		final MontagePlan plan = new MontagePlan(w, h, o.columns, o.rows, o.overlap, o.jitter, o.offsetError, o.seed);
		final EmTextures textures = o.textures != null ? o.textures : EmTextures.best();

		// the specimen raster covers every tile's footprint plus the largest displacement of the model
		double shift = 0;
		final double[] u = new double[2];
		for (int i = 0; i <= 64; i++) {
			final double t = i / 64.0;
			for (final double[] p : new double[][] { { t * (w - 1), 0 }, { t * (w - 1), h - 1 }, { 0, t * (h - 1) },
				{ w - 1, t * (h - 1) } })
			{
				lens.apply(p[0], p[1], u);
				shift = Math.max(shift, Math.hypot(u[0] - p[0], u[1] - p[1]));
			}
		}
		final double margin = Math.min(4096, Math.ceil(shift) + 8);
		double minX = Double.POSITIVE_INFINITY, minY = minX, maxX = Double.NEGATIVE_INFINITY, maxY = maxX;
		for (final double[] p : plan.offsets) {
			minX = Math.min(minX, p[0]);
			minY = Math.min(minY, p[1]);
			maxX = Math.max(maxX, p[0] + w);
			maxY = Math.max(maxY, p[1] + h);
		}
		final double x0 = Math.floor(minX - margin), y0 = Math.floor(minY - margin);
		final List<MosaicSpecimen.Defect> world = new ArrayList<>();
		for (final MosaicSpecimen.Defect d : o.worldDefects)
			world.add(new MosaicSpecimen.Defect(d.kind, d.x + plan.offsets[0][0], d.y + plan.offsets[0][1], d.w, d.h, d.period));
		final MosaicSpecimen specimen = new MosaicSpecimen(textures, x0, y0, (int) Math.ceil(maxX + margin - x0),
			(int) Math.ceil(maxY + margin - y0), o.seed, world);

		Files.createDirectories(dir);
		final List<ProjectXml.Patch> patches = new ArrayList<>();
		final List<String> oids = new ArrayList<>();
		final List<short[]> images = new ArrayList<>();
		final List<String> files = new ArrayList<>();
		final double max = o.bitDepth == 8 ? 255 : 65535;
		final double lo = o.bitDepth == 8 ? 0 : LOW16, hi = o.bitDepth == 8 ? 255 : HIGH16;
		for (int i = 0; i < plan.size(); i++) {
			final int dup = o.duplicateOf != null && i < o.duplicateOf.length ? o.duplicateOf[i] : -1;
			final short[] px = dup >= 0 && dup < i ? images.get(dup) : renderTile(specimen, lens, w, h,
				plan.offsets[i], o, i, lo, hi, max);
			images.add(px);
			String file = String.format("img_%03d.tif", i);
			if (dup >= 0 && dup < i && o.duplicateSameFile) file = files.get(dup);
			else save(dir.resolve(file), px, w, h, o.bitDepth);
			files.add(file);
			final String oid = Integer.toString(101 + 7 * i);
			oids.add(oid);
			patches.add(new ProjectXml.Patch(oid, "tile " + i, file, w, h, o.bitDepth == 8 ? 0 : 1, lo, hi,
				plan.xmlOffsets[i][0], plan.xmlOffsets[i][1]));
		}
		final Path project = dir.resolve("project.xml");
		ProjectXml.write(project, "test montage seed " + o.seed, patches);
		return new RenderedMontage(dir, project, o.field != null ? Double.NaN : k, cx, cy, w, h, oids, plan.offsets, plan.xmlOffsets);
	}

	/** Eq. (1)-(2): the undistorted position of distorted tile pixel (x, y). */
	static double[] undistort(final double k, final double cx, final double cy, final double x, final double y) {
		final double dx = x - cx, dy = y - cy, s = 1 / (1 + k * (dx * dx + dy * dy));
		return new double[] { cx + dx * s, cy + dy * s };
	}

	private static short[] renderTile(final MosaicSpecimen specimen, final PointMap lens, final int w, final int h, final double[] offset, final Options o, final int index, final double lo,
		final double hi, final double max)
	{
		final Random random = new Random(o.seed * 1000003L + index * 7919L + 17);
		final double gain = 1 + o.exposure * (2 * random.nextDouble() - 1), bias = 0.5 * o.exposure * (2 * random
			.nextDouble() - 1);
		final List<MosaicSpecimen.Defect> defects = o.tileDefects.getOrDefault(index, Collections.emptyList());
		final short[] out = new short[w * h];
		final double[] u = new double[2];
		for (int y = 0; y < h; y++) {
			for (int x = 0; x < w; x++) {
				lens.apply(x, y, u);
				double v = specimen.value(offset[0] + u[0], offset[1] + u[1]);
				for (final MosaicSpecimen.Defect d : defects) if (d.contains(x, y)) v = d.value(x, y);
				v = gain * v + bias + o.noise * random.nextGaussian();
				final long q = Math.round(lo + v * (hi - lo));
				out[y * w + x] = (short) Math.max(0, Math.min((long) max, q));
			}
		}
		return out;
	}

	private static void save(final Path file, final short[] px, final int w, final int h, final int bitDepth) {
		final ImageProcessor ip;
		if (bitDepth == 8) {
			final byte[] b = new byte[px.length];
			for (int i = 0; i < b.length; i++) b[i] = (byte) px[i];
			ip = new ByteProcessor(w, h, b);
		}
		else ip = new ShortProcessor(w, h, px, null);
		if (!IJ.saveAsTiff(new ImagePlus(file.getFileName().toString(), ip), file.toString()))
			throw new IllegalStateException("ImageJ could not write " + file);
	}
}
