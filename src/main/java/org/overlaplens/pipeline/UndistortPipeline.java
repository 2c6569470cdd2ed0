package org.overlaplens.pipeline;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.overlaplens.OverlapLensException;
import org.overlaplens.util.AtomicFiles;
import org.overlaplens.image.GreyTileImage;
import org.overlaplens.io.RenderSpecsFile;
import org.overlaplens.model.Affine2D;
import org.overlaplens.model.AffineFreeCorrection;
import org.overlaplens.model.LensModel;
import org.overlaplens.model.ModelJson;
import org.overlaplens.model.PointMap;
import org.overlaplens.render.ImageUrl;
import org.overlaplens.render.TilePlacementSpec;
import org.overlaplens.render.TileSpec;
import org.overlaplens.render.TransformSpec;
import org.overlaplens.resample.InverseGrid;
import org.overlaplens.resample.StripResampler;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2ProjectWriter;
import org.overlaplens.util.Parallel;

/**
 * {@code undistort}: corrected tile images for tools that take plain images (BigStitcher, Fiji's Grid/Collection
 * stitching). Each tile of the model's size is resampled by inverse mapping through the correction without its
 * least-squares affine (AffineFreeCorrection: the pixel size is kept) - output pixel (x, y) is the corrected
 * coordinate (x + x0, y + y0), its value the raw tile's at the inverse there - into DIR/&lt;name&gt;.tif, same bit
 * depth, on a canvas {@link #canvas} that holds every raw pixel, strip by strip; corrected coordinates with no
 * raw pixel are 0. Then the project (or the render specs) is written to DIR under its own name, pointing at the
 * new images with the canvas's size and origin, with the lens correction removed from render tiles' transforms
 * (it is now in the pixels). Images first, the project last: a failed run leaves
 * no project pointing at missing tiles.
 */
public final class UndistortPipeline {

	private UndistortPipeline() {}

	/** The stage of undistort's progress lines. */
	static final String STAGE = "undistort";

	/** Output rows resampled at a time (a strip of the TIFF). */
	static final int STRIP_ROWS = 64;
	/** Spacing of the inverse map's nodes (see {@link InverseGrid}). */
	static final int GRID_STEP = 16;

	/** What undistort wrote. */
	public static final class Summary {
		public final Path project;
		/** Patch oid -> corrected image. */
		public final Map<String, Path> images;
		public final List<String> skipped;

		Summary(final Path project, final Map<String, Path> images, final List<String> skipped) {
			this.project = project;
			this.images = images;
			this.skipped = skipped;
		}
	}

	/** undistort's options ({@link UndistortOptionSpecs#SET} declares each once). */
	public static final class Options {
		/** A TrakEM2 project or render tile specs (never modified). */
		public Path input;
		/** result.json of estimate or fit (its "model"). */
		public Path model;
		/** Folder for the corrected tiles and the project or specs. */
		public Path out;
		public StripResampler.Interpolation interpolation = StripResampler.Interpolation.BICUBIC;
		/** Rows of a strip are resampled in parallel; the output is the same for any count. */
		public int threads = Runtime.getRuntime().availableProcessors();
		/** Replace output files that exist already in DIR (never an input). */
		public boolean force;
		/**
		 * Put a pooled model on the layers its "layers_differing" names (refused otherwise,
		 * {@link PerLayerModels#refuseDiffering}).
		 */
		public boolean allowDifferingLayers;

		/** Refuses options out of their bounds in one line naming the option. */
		public void validate() {
			UndistortOptionSpecs.SET.checkRequired(this);
			if (interpolation == null) throw OverlapLensException.badOption("--interpolation is required");
			UndistortOptionSpecs.SET.check(this);
		}
	}

	/** @param progress each tile written (stage "undistort") and warnings, one line each */
	public static Summary run(final Options options, final Progress progress) {
		options.validate();
		final Path input = options.input, resultJson = options.model, outDir = options.out;
		final StripResampler.Interpolation interpolation = options.interpolation;
		final int threads = options.threads;
		final boolean force = options.force, allowDifferingLayers = options.allowDifferingLayers;
		final Map<String, Object> root = ApplyPipeline.readRoot(resultJson);
		@SuppressWarnings("unchecked")
		final Map<String, Object> model = (Map<String, Object>) root.get("model");
		// the same warning as apply's, in its words: a verdict other than "apply" resamples tiles it should not
		ApplyPipeline.warnUnlessApply(root, resultJson, progress);
		final LensModel lens = ModelJson.lensModel(model, resultJson);
		final int[] tile = ModelJson.tileSize(model, resultJson);
		final String fold = lens.foldProblem();
		if (fold != null) throw OverlapLensException.inFile(resultJson, fold + "; it has no inverse to resample with");
		final Path outProject = outDir.resolve(input.getFileName().toString());
		if (AtomicFiles.sameFile(input, outProject)) throw OverlapLensException.inFile(outDir, "holds the input " +
			input.getFileName() + ", which the undistorted copy would replace; choose another --out");
		AtomicFiles.refuseInput(resultJson, outProject, "--model file");

		final MontageInput source = MontageInput.read(input);
		final List<TrakEM2Patch> patches = source.project.patches();
		if (!allowDifferingLayers) PerLayerModels.refuseDiffering(root, resultJson, source.project, "undistort", false);
		if (patches.isEmpty()) throw OverlapLensException.inFile(input, "has no tiles");
		// which tiles, and where their images go: refuse every collision before anything is written
		final Map<String, Path> images = new LinkedHashMap<>();
		final Map<Path, TrakEM2Patch> byOutput = new LinkedHashMap<>();
		final List<String> skipped = new ArrayList<>();
		for (final TrakEM2Patch p : patches) {
			if (p.sliceIndex >= 0) throw OverlapLensException.inFile(input, p + " is slice " + p.sliceIndex + " of a stack; " +
				"undistort reads single images");
			if (source.render == null && p.hasCoordinateTransform()) throw OverlapLensException.inFile(input, p +
				" already has a coordinate transform; undistort the uncorrected project (the one estimate measured)");
			if (p.oWidth != tile[0] || p.oHeight != tile[1]) {
				progress.warning(String.format(Locale.ROOT, "%s is %d x %d px, not the model's %d x %d; left as it is",
					p, p.oWidth, p.oHeight, tile[0], tile[1]));
				skipped.add(p.oid);
				continue;
			}
			final Path out = outDir.resolve(baseName(p.imagePath) + ".tif").toAbsolutePath().normalize();
			final TrakEM2Patch other = byOutput.put(out, p);
			if (other != null) throw OverlapLensException.inFile(input, p + " and " + other + " both have images named " +
				baseName(p.imagePath) + "; undistort writes DIR/<name>.tif and cannot keep both");
			images.put(p.oid, out);
		}
		if (images.isEmpty()) throw OverlapLensException.inFile(input, "no tile has the model's size " + tile[0] + " x " +
			tile[1] + " px");
		for (final TrakEM2Patch p : patches) for (final Path out : byOutput.keySet())
			if (AtomicFiles.sameFile(p.imagePath, out)) throw OverlapLensException.inFile(outDir, "holds the input image " +
				p.imagePath.getFileName() + ", which its corrected tile would replace; choose another --out");
		for (final Path out : byOutput.keySet()) if (AtomicFiles.sameFile(input, out) || AtomicFiles.sameFile(resultJson,
			out)) throw OverlapLensException.inFile(out, "is an input; choose another --out");
		// nothing that was there before is replaced without --force
		for (final Path out : byOutput.keySet()) AtomicFiles.refuseExisting(out, force);
		AtomicFiles.refuseExisting(outProject, force);
		// a missing tile must fail the run before the first corrected tile is written
		for (final String oid : images.keySet()) {
			final Path raw = source.project.patch(oid).imagePath;
			if (!Files.isRegularFile(raw)) throw OverlapLensException.inFile(raw, "no such image file");
		}
		prepareFolder(outDir);

		// one inverse map for all tiles (one camera, one tile size): the correction without its affine part (the pixel
		// size is kept), over a canvas that holds every raw pixel (none is lost at the borders)
		final AffineFreeCorrection written = AffineFreeCorrection.of(lens, tile[0], tile[1]);
		final int[] frame = canvas(written, tile[0], tile[1]);
		final double[] g = written.removed();
		final InverseGrid grid = new InverseGrid((x, y, o) -> {
			Affine2D.apply(g, x + frame[0], y + frame[1], o);
			lens.inverse(o[0], o[1], o);
		}, frame[2], frame[3], GRID_STEP);
		final String canvasLine = String.format(Locale.ROOT, "; the corrected tiles are %d x %d px (raw %d x %d) with " +
			"pixel (0, 0) at corrected (%d, %d), so every raw pixel is kept, and the correction's affine part (area scale " +
			"%.5f) is left out, so the pixel size is kept", frame[2], frame[3], tile[0], tile[1], frame[0], frame[1], written
				.areaScale());
		try (Parallel parallel = new Parallel(threads)) {
			int done = 0;
			for (final Map.Entry<String, Path> e : images.entrySet()) {
				final TrakEM2Patch p = source.project.patch(e.getKey());
				undistort(p, grid, interpolation, e.getValue(), parallel);
				progress.step(STAGE, ++done, images.size(), String.format(Locale.ROOT, "%s: %s -> %s", p, p.imagePath
					.getFileName(), e.getValue()));
			}
		}

		// the relinked project's fresh mipmaps folder exists with it, as apply's does (TrakEM2 warns otherwise)
		final Map<String, int[]> frames = new LinkedHashMap<>();
		for (final String oid : images.keySet()) frames.put(oid, frame);
		if (source.render == null) {
			final TrakEM2ProjectWriter.Corrected relinked = TrakEM2ProjectWriter.relinked(source.project, images,
				outProject, frames);
			AtomicFiles.writeBytes(outProject, relinked.bytes);
			AtomicFiles.createMissingFolders(TrakEM2ProjectWriter.mipmapsDir(outProject, relinked.mipmapsFolder),
				TrakEM2ProjectWriter.MIPMAPS_FOLDER);
		}
		else AtomicFiles.write(outProject, RenderSpecsFile.encode(renderSpecs(source, images, input, frame)));
		progress.stage(STAGE, String.format(Locale.ROOT, "undistorted %d of %d tiles (%s) -> %s", images.size(),
			patches.size(), interpolation.name().toLowerCase(Locale.ROOT), outProject) + canvasLine);
		return new Summary(outProject, images, skipped);
	}

	private static void undistort(final TrakEM2Patch p, final InverseGrid grid,
		final StripResampler.Interpolation interpolation, final Path out, final Parallel parallel)
	{
		try (GreyTileImage raw = GreyTileImage.open(p.imagePath)) {
			if (raw.width != p.oWidth || raw.height != p.oHeight) throw OverlapLensException.inFile(p.imagePath, "is " +
				raw.width + " x " + raw.height + " px but the project says " + p.oWidth + " x " + p.oHeight);
			final int w = raw.width, h = raw.height, ow = grid.width;
			final float max = raw.bitDepth == 8 ? 255 : 65535;
			final float[] strip = new float[STRIP_ROWS * ow];
			AtomicFiles.write(out, GreyTileImage.tiff(ow, grid.height, raw.bitDepth, STRIP_ROWS, (y0, rows, pixels) -> {
				final int[] band = StripResampler.rawRows(grid, y0, rows, h);
				final int n = band[1] - band[0];
				final float[] rawRows = new float[Math.max(0, n) * w];
				raw.readRows(band[0], n, rawRows);
				parallel.forEach(rows, 4, (from, to) -> StripResampler.resample(grid, y0 + from, to - from, rawRows, band[0],
					n, w, h, interpolation, 0f, strip, from * ow));
				for (int i = 0; i < rows * ow; i++) {
					final float v = Math.round(strip[i]);
					pixels[i] = (short) (v < 0 ? 0 : v > max ? max : v);
				}
			}));
		}
	}

	/**
	 * {x, y, width, height} of the corrected tile: the integer canvas, in corrected coordinates, that holds the
	 * corrected position of every raw pixel centre. The correction is one-to-one and near the identity, so the
	 * image of the tile's border bounds it; every border pixel is taken.
	 */
	static int[] canvas(final PointMap correction, final int w, final int h) {
		double x0 = Double.POSITIVE_INFINITY, y0 = x0, x1 = Double.NEGATIVE_INFINITY, y1 = x1;
		final double[] o = new double[2];
		for (int i = 0; i < 2 * (w + h); i++) {
			final double x = i < w ? i : i < 2 * w ? i - w : i < 2 * w + h ? 0 : w - 1;
			final double y = i < w ? 0 : i < 2 * w ? h - 1 : i < 2 * w + h ? i - 2 * w : i - 2 * w - h;
			correction.apply(x, y, o);
			x0 = Math.min(x0, o[0]);
			x1 = Math.max(x1, o[0]);
			y0 = Math.min(y0, o[1]);
			y1 = Math.max(y1, o[1]);
		}
		final int bx = (int) Math.floor(x0), by = (int) Math.floor(y0);
		return new int[] { bx, by, (int) Math.ceil(x1) - bx + 1, (int) Math.ceil(y1) - by + 1 };
	}

	/**
	 * The specs with each corrected tile's image replaced, its lens correction removed, its size the canvas's and a
	 * translation to the canvas origin first (so the content stays where it was).
	 */
	private static Object renderSpecs(final MontageInput source, final Map<String, Path> images, final Path file,
		final int[] frame)
	{
		final Map<String, Path> byTile = new LinkedHashMap<>();
		for (final Map.Entry<String, Path> e : images.entrySet())
			byTile.put(source.tileOf(source.project.patch(e.getKey())).tileId, e.getValue());
		final List<Map<String, Object>> out = new ArrayList<>();
		for (final TileSpec t : source.render.tiles()) {
			final Path img = byTile.get(t.tileId);
			if (img == null) {
				out.add(t.toJson());
				continue;
			}
			final TransformSpec kept = TilePlacementSpec.withoutLensCorrection(t.transforms, source.render.shared(), file,
				"tile " + t.tileId);
			final List<TransformSpec> moved = new ArrayList<>();
			moved.add(TransformSpec.leaf(null, null, "mpicbg.trakem2.transform.TranslationModel2D", frame[0] + " " +
				frame[1]));
			final TransformSpec rest = kept == null ? t.transforms : kept;
			if (rest.isList()) moved.addAll(rest.children());
			else moved.add(rest);
			final Map<String, Object> m = t.toJson(ImageUrl.of(img), TransformSpec.list(moved));
			m.put("width", (double) frame[2]);
			m.put("height", (double) frame[3]);
			out.add(m);
		}
		return source.render.toJson(out);
	}

	private static String baseName(final Path image) {
		final String n = image.getFileName().toString();
		final int dot = n.lastIndexOf('.');
		return dot > 0 ? n.substring(0, dot) : n;
	}

	private static void prepareFolder(final Path out) {
		AtomicFiles.createFolders(out, "the output folder");
	}
}
