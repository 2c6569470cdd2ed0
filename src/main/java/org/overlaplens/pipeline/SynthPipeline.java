package org.overlaplens.pipeline;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.SplittableRandom;

import org.overlaplens.OverlapLensException;
import org.overlaplens.util.AtomicFiles;
import org.overlaplens.util.NumberText;
import org.overlaplens.image.TextureImages;
import org.overlaplens.image.TiffStripWriter;
import org.overlaplens.io.LensCalibrationFile;
import org.overlaplens.model.PointMap;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.synth.CalibrationField;
import org.overlaplens.model.FieldError;
import org.overlaplens.synth.MontageGeometry;
import org.overlaplens.synth.MontageSynthesizer;
import org.overlaplens.synth.Specimen;
import org.overlaplens.synth.TextureLayer;
import org.overlaplens.synth.MontageTruth;
import org.overlaplens.io.TruthFile;
import org.overlaplens.trakem2.NonLinearTransform;
import org.overlaplens.trakem2.TrakEM2ProjectCreator;

/**
 * The work of `synth`: renders a synthetic montage with known distortion and offsets into a folder:
 * one TIFF per tile (tile_rR_cC.tif), truth.json ({@link MontageTruth}) and a TrakEM2 project.xml placing the
 * tiles at the (optionally perturbed) offsets. project.xml is written last, so its presence means the
 * montage is complete.
 */
public final class SynthPipeline {

	public static final String PROJECT = "project.xml", TRUTH = "truth.json";

	/** The report's regime: K = 2e-11 px^-2 for 12288 px tiles (about 13 px shift at a corner). */
	public static final double REPORT_K = 2e-11;
	/** Default centre as a fraction of the tile: a few percent off the middle. */
	public static final double CENTER_X = 0.52, CENTER_Y = 0.48;
	/** Contrast of the texture layer when --texture is given, and its scale (world px per image px). */
	public static final double TEXTURE_STRENGTH = 0.3, TEXTURE_SCALE = 1.0;

	/** What to make; the defaults are the CLI's. */
	public static final class Options {
		public Path out;
		public int tile = 2048;
		/** Tile height; null: square tiles (--tile). */
		public Integer tileHeight;
		public int columns = 2, rows = 2;
		/** null: {@link #defaultK}. */
		public Double k;
		/** null: (0.52, 0.48) x tile. */
		public double[] center;
		/** Gaussian noise sd as a fraction of the full grey range. */
		public double noise = 0.02;
		/** Largest perturbation (px, each axis, uniform) of the offsets written to project.xml. */
		public double offsetError = 0;
		public int bitDepth = 8;
		public long seed = 1;
		public int threads = Runtime.getRuntime().availableProcessors();
		public int supersampling = 1;
		/** Folder of real EM images for the detail layer, or null. */
		public Path texture;
		/** Overwrite an existing project.xml in the output folder. */
		public boolean force;
		/**
		 * FILE.json[#index]: render the tiles through this real calibration's field ({@link CalibrationField})
		 * instead of the division model; null: the division model.
		 */
		public String distortion;
		/** Overlap of grid neighbours as a fraction of the tile (regular grid, 2x2 too); null: the default layouts. */
		public Double overlap;

		/**
		 * Refuses options out of their bounds ({@link SynthOptionSpecs#SET}) or that do not go together, in one line
		 * naming the option, before anything is rendered.
		 */
		public void validate() {
			SynthOptionSpecs.SET.checkRequired(this);
			SynthOptionSpecs.SET.check(this);
			if (columns < 1 || rows < 1 || (long) columns * rows > 10000)
				throw OverlapLensException.badOption("--layout must be CxR with 1 to 10000 tiles");
			if (bitDepth != 8 && bitDepth != 16) throw OverlapLensException.badOption("--bit-depth must be 8 or 16");
			final int h = tileHeight != null ? tileHeight : tile;
			// beyond half a tile the written offsets put a tile nearer another neighbour than its own: not an error
			// of the offsets any more but another montage
			if (offsetError > Math.min(tile, h) / 2.0) throw OverlapLensException.badOption(String.format(Locale.ROOT,
				"--offset-error must be at most half the tile (%s px), not %s", NumberText.integerOrSignificant(Math.min(
					tile, h) / 2.0, 4), NumberText.integerOrSignificant(offsetError, 4)));
			if (k != null && !Double.isFinite(k)) throw OverlapLensException.badOption("--k must be a finite number");
			if (center != null && (center.length != 2 || !Double.isFinite(center[0]) || !Double.isFinite(center[1])))
				throw OverlapLensException.badOption("--center must be X,Y in tile pixels");
			// a lens centre may lie off the tile, but not further than a tile away: beyond, any K that moves the
			// tile's pixels folds it, and the fold would be blamed on --k
			if (center != null && !(center[0] >= -tile && center[0] <= 2.0 * tile && center[1] >= -h && center[1] <= 2.0 *
				h)) throw OverlapLensException.badOption(String.format(Locale.ROOT, "--center must lie within one tile of " +
					"the %d x %d px tile (x %d..%d, y %d..%d), not %s,%s", tile, h, -tile, 2 * tile, -h, 2 * h, NumberText
						.integerOrSignificant(center[0], 4), NumberText.integerOrSignificant(center[1], 4)));
			if (distortion != null && k != null) throw OverlapLensException.badOption("--distortion and --k exclude " +
				"each other (the calibration is the distortion)");
			if (distortion != null && center != null) throw OverlapLensException.badOption("--distortion and --center " +
				"exclude each other (the calibration is the distortion)");
			// truth.json records the seed as a JSON number (a double)
			if (Math.abs(seed) > SynthOptionSpecs.MAX_SEED) throw OverlapLensException.badOption("--seed must be below " +
				"2^53 in magnitude");
		}
	}

	/** What was written. */
	public static final class Result {
		public final Path folder, project, truthFile;
		public final List<Path> tiles;
		public final MontageTruth truth;
		public final double seconds;

		Result(final Path folder, final Path project, final Path truthFile, final List<Path> tiles, final MontageTruth truth,
			final double seconds)
		{
			this.folder = folder;
			this.project = project;
			this.truthFile = truthFile;
			this.tiles = tiles;
			this.truth = truth;
			this.seconds = seconds;
		}

		/** The console line. */
		public String summary() {
			if (truth.distortion() != null)
				return String.format(Locale.ROOT, "wrote %d tile%s of %dx%d px (%d-bit, layout %s, calibration %s #%s, " +
					"%.3g px rms / %.3g px max modulo affine), %s and %s to %s in %.1f s", tiles.size(), tiles.size() == 1 ? "" : "s",
					truth.tileWidth, truth.tileHeight, truth.bitDepth, truth.layout(), truth.distortion().get("id"),
					truth.distortion().get("index"), truth.distortion().get("field_rms_px"), truth.distortion().get("field_max_px"),
					PROJECT, TRUTH, folder, seconds);
			return String.format(Locale.ROOT, "wrote %d tile%s of %dx%d px (%d-bit, layout %s, K=%.4g, centre=(%.1f, %.1f)), " +
				"%s and %s to %s in %.1f s", tiles.size(), tiles.size() == 1 ? "" : "s", truth.tileWidth, truth.tileHeight, truth.bitDepth,
				truth.layout(), truth.k, truth.centerX, truth.centerY, PROJECT, TRUTH, folder, seconds);
		}
	}

	private SynthPipeline() {}

	/** K = 2e-11 (12288 / tile)^2: the same relative distortion as the report's tiles. */
	public static double defaultK(final int tile) {
		final double s = MontageGeometry.REPORT_TILE / tile;
		return REPORT_K * s * s;
	}

	/** Oid TrakEM2ProjectCreator gives the i-th patch (the layer set and layer come first; checked by a test). */
	static String patchOid(final int index) {
		return Integer.toString(5 + index);
	}

	public static Result run(final Options o) {
		return run(o, Progress.NONE);
	}

	/** As {@link #run(Options)}, with a progress step as each tile is written (stage "synth"). */
	public static Result run(final Options o, final Progress progress) {
		final long start = System.nanoTime();
		o.validate();
		final Path dir = o.out;
		final Path project = dir.resolve(PROJECT);
		if (Files.exists(project) && !o.force)
			throw OverlapLensException.inFile(project, "exists already; choose another --out folder or pass --force");
		if (Files.exists(dir) && !Files.isDirectory(dir)) throw OverlapLensException.inFile(dir, "exists and is not a folder");
		AtomicFiles.refuseUncreatableFolder(dir, "the output folder"); // before rendering, not after

		final LensCalibrationFile.Calibration calibration = o.distortion == null ? null :
			LensCalibrationFile.select(o.distortion);
		final int h = o.tileHeight != null ? o.tileHeight : o.tile;
		final double k = calibration != null ? 0 : o.k != null ? o.k : defaultK(o.tile);
		final double cx = o.center != null ? o.center[0] : CENTER_X * o.tile;
		final double cy = o.center != null ? o.center[1] : CENTER_Y * h;
		final RadialDivisionModel model = RadialDivisionModel.exact(o.tile, h, k, cx, cy);
		if (!model.isMonotoneOver(o.tile - 1, h - 1))
			throw new OverlapLensException(String.format(Locale.ROOT,
				"--k %.4g folds the image inside a %d px tile (|K| r^2 must stay below 1 out to the corners%s)", k, o.tile,
				o.center == null ? "" : ", r from --center " + NumberText.integerOrSignificant(cx, 4) + "," + NumberText.integerOrSignificant(cy, 4)));

		// without --force no file of the folder is replaced, tiles and truth.json no more than project.xml
		final PointMap field = calibration == null ? model : field(calibration.transform, o.tile, h);
		final MontageGeometry names = MontageGeometry.grid(o.tile, h, o.columns, o.rows, o.seed,
			o.overlap == null ? Double.NaN : o.overlap);
		final List<Path> outputs = new ArrayList<>();
		outputs.add(dir.resolve(TRUTH));
		for (final MontageGeometry.Tile t : names.tiles()) outputs.add(dir.resolve(t.name + ".tif"));
		if (calibration != null) {
			// the calibration is an input: never overwritten, not even with --force
			final int hash = o.distortion.lastIndexOf('#');
			final Path input = Path.of(hash < 0 ? o.distortion : o.distortion.substring(0, hash));
			final List<Path> all = new ArrayList<>(outputs);
			all.add(project);
			for (final Path f : all) {
				try {
					if (Files.exists(f) && Files.isSameFile(f, input))
						throw OverlapLensException.badOption("--distortion " + input + " is an output of synth in --out; move it away");
				}
				catch (final java.io.IOException e) {
					throw OverlapLensException.inFile(f, "cannot compare with --distortion: " + AtomicFiles.describe(e));
				}
			}
		}
		if (!o.force) {
			for (final Path f : outputs) if (Files.exists(f, java.nio.file.LinkOption.NOFOLLOW_LINKS))
				throw OverlapLensException.inFile(f, "exists already; choose another --out folder or pass --force");
		}

		final TextureLayer texture = o.texture == null ? null : TextureImages.load(o.texture, TEXTURE_SCALE);
		final Specimen specimen = new Specimen(o.seed, texture, TEXTURE_STRENGTH);
		final MontageGeometry geometry = names;
		final MontageSynthesizer synth = new MontageSynthesizer(specimen, field, o.tile, h, o.noise, o.bitDepth,
			o.supersampling, o.seed);

		// offsets written to the XML: the first tile stays exact, the others move by up to +-offsetError
		final SplittableRandom random = new SplittableRandom(o.seed ^ 0x0FF5E7L);
		final List<MontageTruth.TileTruth> tiles = new ArrayList<>();
		final List<TrakEM2ProjectCreator.NewPatch> patches = new ArrayList<>();
		final List<Path> files = new ArrayList<>();
		for (final MontageGeometry.Tile t : geometry.tiles()) {
			double ex = 0, ey = 0;
			if (o.offsetError > 0 && t.index > 0) {
				ex = o.offsetError * (2 * random.nextDouble() - 1);
				ey = o.offsetError * (2 * random.nextDouble() - 1);
			}
			final String file = t.name + ".tif";
			tiles.add(new MontageTruth.TileTruth(patchOid(t.index), t.name, file, t.row, t.column, t.x, t.y, t.x + ex, t.y + ey));
			patches.add(new TrakEM2ProjectCreator.NewPatch(t.name, file, o.tile, h, o.bitDepth == 8 ? 0 : 1, 0,
				synth.maxValue(), t.x + ex, t.y + ey));
			final Path path = dir.resolve(file);
			files.add(path);
			AtomicFiles.write(path, out -> {
				final TiffStripWriter tiff = new TiffStripWriter(out, o.tile, h, o.bitDepth, MontageSynthesizer.STRIP_ROWS);
				synth.renderTile(t, o.threads, tiff::strip);
				tiff.finish();
			});
			progress.step("synth", files.size(), geometry.tiles().size(), "tile " + file + " written");
		}
		final MontageTruth truth = new MontageTruth(k, cx, cy, o.tile, h, o.columns, o.rows, o.bitDepth, o.supersampling, o.noise,
			o.offsetError, o.seed, o.texture == null ? null : o.texture.toString(), tiles,
			calibration == null ? null : describe(o.distortion, calibration, (CalibrationField) field));
		final Path truthFile = dir.resolve(TRUTH);
		AtomicFiles.write(truthFile, TruthFile.encode(truth));
		AtomicFiles.write(project, TrakEM2ProjectCreator.encode("synthetic montage " + geometry.layout() + " seed " +
			o.seed, patches));
		return new Result(dir, project, truthFile, files, truth, (System.nanoTime() - start) * 1e-9);
	}

	/** A calibration's field on width x height tiles (scaled, cropped, its affine removed: {@link CalibrationField}). */
	public static CalibrationField field(final NonLinearTransform calibration, final int width, final int height) {
		return new CalibrationField(calibration, calibration.width(), calibration.height(), width, height);
	}

	/**
	 * The true distortion of a montage synth wrote (distorted -> undistorted tile pixels): the calibration
	 * field of truth.json's "distortion" (rebuilt from its data string), or the division model.
	 */
	public static PointMap trueField(final MontageTruth truth, final Object file) {
		final Map<String, Object> d = truth.distortion();
		if (d == null) return truth.model();
		if (!(d.get("data_string") instanceof String))
			throw OverlapLensException.inFile(file, "distortion.data_string must be a string");
		try {
			return field(NonLinearTransform.parse((String) d.get("data_string")), truth.tileWidth, truth.tileHeight);
		}
		catch (final IllegalArgumentException e) {
			throw OverlapLensException.inFile(file, "distortion.data_string: " + e.getMessage());
		}
	}

	/** truth.json's "distortion": where the field came from and how it was fitted to the tile. */
	private static Map<String, Object> describe(final String option, final LensCalibrationFile.Calibration c,
		final CalibrationField f)
	{
		final int hash = option.lastIndexOf('#');
		final Map<String, Object> m = new LinkedHashMap<>();
		m.put("source", hash < 0 ? option : option.substring(0, hash));
		m.put("index", c.index);
		m.put("id", c.id);
		m.put("class", c.className);
		m.put("data_string", c.dataString);
		m.put("frame_size", new int[] { f.frameWidth, f.frameHeight });
		m.put("scale", f.scale);
		m.put("frame_offset", new double[] { f.offsetX, f.offsetY });
		final double[][] a = f.removedAffine();
		m.put("affine_removed", new double[] { a[0][0], a[0][1], a[0][2], a[1][0], a[1][1], a[1][2] });
		final FieldError size = f.uncorrected();
		m.put("field_rms_px", size.rms);
		m.put("field_max_px", size.max);
		m.put("field_grid", size.grid);
		return m;
	}

	/** "CxR" (e.g. 2x2) as {columns, rows}. */
	public static int[] parseLayout(final String s) {
		final String[] p = s.trim().toLowerCase(java.util.Locale.ROOT).split("x");
		try {
			if (p.length == 2) return new int[] { Integer.parseInt(p[0].trim()), Integer.parseInt(p[1].trim()) };
		}
		catch (final NumberFormatException e) {
			// falls through to the message
		}
		throw OverlapLensException.badOption("--layout must be CxR, e.g. 2x2 or 3x2 (got '" + s + "')");
	}

	/** "X,Y" as {x, y}; {@code option} names it in the message. */
	public static double[] parsePair(final String s, final String option) {
		final String[] p = s.split(",");
		try {
			if (p.length == 2) return new double[] { Double.parseDouble(p[0].trim()), Double.parseDouble(p[1].trim()) };
		}
		catch (final NumberFormatException e) {
			// falls through to the message
		}
		throw new OverlapLensException(option + " must be X,Y (got '" + s + "')");
	}
}
