package org.overlaplens.testmontage;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.stream.Stream;

import org.overlaplens.io.LensCalibrationFile;
import org.overlaplens.io.TruthFile;
import org.overlaplens.model.PointMap;
import org.overlaplens.pipeline.SynthPipeline;
import org.overlaplens.model.FieldError;
import org.overlaplens.synth.MontageTruth;
import org.overlaplens.trakem2.NonLinearTransform;
import org.overlaplens.util.Json;

/**
 * Benchmark (not a unit test), run by scripts/bench-fields.sh (issue 15 item 1): montages rendered by synth
 * through real lens calibrations' fields (synth --distortion, their best-fit affine removed), in three
 * geometries, estimated by the real {@code estimate} with its defaults (or the options of {@code -Dbench.args},
 * e.g. the method's own path {@code --model division --tile-model translation}); the written correction (result.json's
 * nonlinear_transform, what corrected.xml gets) is judged against the true field over the whole tile
 * ({@link FieldError}: 41 x 41 grid, modulo the least-squares affine), next to no correction at all.
 * <p>
 * Args: [calibrations=3|all] [tile=1280x1080] [geometries=all|2x2-10,3x3-20,3x3-50] [jobs=cores] [file=CALIBRATIONS]
 * where calibrations counts distinct fields (the 42 calibrations of ../shared hold 15 distinct data strings).
 */
public final class BenchFields {

	/** synth --texture for the montages when the property bench.texture names a folder of EM images (real texture). */
	static final Path TEXTURE = System.getProperty("bench.texture") == null ? null : Paths.get(System.getProperty(
		"bench.texture"));

	static final Path CALIBRATIONS = Paths.get("..", "shared", "data", "render-lens-calibrations", "calibrations.json");

	/** The geometries of issue 15: the report's 2x2 (Table 1, about 10% overlap), 3x3 with 20% and 50%. */
	enum Geometry {
		REPORT_2X2("2x2-10", 2, 2, null), GRID_3X3_20("3x3-20", 3, 3, 0.2), GRID_3X3_50("3x3-50", 3, 3, 0.5);

		final String label;
		final int columns, rows;
		final Double overlap;

		Geometry(final String label, final int columns, final int rows, final Double overlap) {
			this.label = label;
			this.columns = columns;
			this.rows = rows;
			this.overlap = overlap;
		}

		static Geometry of(final String label) {
			for (final Geometry g : values()) if (g.label.equals(label)) return g;
			throw new IllegalArgumentException("geometry must be one of 2x2-10, 3x3-20, 3x3-50, not " + label);
		}
	}

	/** One montage: the uncorrected and the corrected field error, or why estimate failed. */
	static final class Outcome {
		final int index;
		final String id;
		final FieldError none, corrected;
		final String model, failure;
		/** result.json's verdict decision (null when estimate failed). */
		final String decision;

		Outcome(final int index, final String id, final FieldError none, final FieldError corrected, final String model,
			final String failure)
		{
			this(index, id, none, corrected, model, failure, null);
		}

		Outcome(final int index, final String id, final FieldError none, final FieldError corrected, final String model,
			final String failure, final String decision)
		{
			this.index = index;
			this.id = id;
			this.none = none;
			this.corrected = corrected;
			this.model = model;
			this.failure = failure;
			this.decision = decision;
		}

		boolean worse() {
			return corrected != null && corrected.rms > none.rms;
		}

		/** The verdict said "apply" to a correction worse than none over the tile: what issue 25 forbids. */
		boolean appliedWorse() {
			return worse() && "apply".equals(decision);
		}
	}

	/**
	 * {@code -Dbench.renderer=testmontage}: render with {@link MontageRenderer} (independent of synth) instead
	 * of {@code synth --distortion}; the field and the judging are the same.
	 */
	static final boolean SECOND_RENDERER = "testmontage".equals(System.getProperty("bench.renderer"));

	/** {@code -Dbench.args}: estimate's options, space-separated (empty: its defaults). */
	static final String[] ESTIMATE_ARGS = System.getProperty("bench.args", "").trim().isEmpty() ? new String[0] : System
		.getProperty("bench.args").trim().split("\\s+");

	private BenchFields() {}

	public static void main(final String[] args) throws Exception {
		final Path file = args.length > 4 ? Paths.get(args[4]) : CALIBRATIONS;
		if (!Files.isRegularFile(file)) {
			System.out.println("# skipped: " + file + " is absent (the real lens calibrations of ../shared)");
			return;
		}
		final List<LensCalibrationFile.Calibration> all = distinct(LensCalibrationFile.read(file));
		final int count = args.length > 0 && !args[0].equals("all") ? Math.min(Integer.parseInt(args[0]), all.size()) : args
			.length > 0 ? all.size() : Math.min(3, all.size());
		final String[] size = (args.length > 1 ? args[1] : "1280x1080").split("x");
		final int width = Integer.parseInt(size[0]), height = size.length > 1 ? Integer.parseInt(size[1]) : width;
		final List<Geometry> geometries = new ArrayList<>();
		if (args.length > 2 && !args[2].equals("all")) for (final String g : args[2].split(",")) geometries.add(Geometry.of(g.trim()));
		else geometries.addAll(Arrays.asList(Geometry.values()));
		final int jobs = args.length > 3 ? Integer.parseInt(args[3]) : Runtime.getRuntime().availableProcessors();
		final List<LensCalibrationFile.Calibration> used = all.subList(0, count);
		System.out.printf(Locale.ROOT, "# %s: %d distinct fields, using %d; %dx%d px tiles (the 2560x2160 frame scaled by " +
			"1/%.4g, centred); " + (SECOND_RENDERER ? "the tests' MontageRenderer, offset error 4, seed 1;" :
				"synth --offset-error 4 --seed 1;") + " estimate %s--threads 1, %d at a time%n", file,
			all.size(), count, width, height, Math.min(2560.0 / width, 2160.0 / height), ESTIMATE_ARGS.length == 0 ?
				"(defaults) " : String.join(" ", ESTIMATE_ARGS) + " ", jobs);
		final Path work = Files.createTempDirectory("bench-fields");
		final ExecutorService pool = Executors.newFixedThreadPool(jobs);
		try {
			System.out.println("geometry,calibration,id,none_rms_px,none_max_px,rms_px,max_px,model,failure");
			final List<List<Future<Outcome>>> futures = new ArrayList<>();
			for (final Geometry g : geometries) {
				final List<Future<Outcome>> runs = new ArrayList<>();
				for (final LensCalibrationFile.Calibration c : used)
					runs.add(pool.submit(() -> run(file, c, g, width, height, 1, work.resolve(g.label + "-" + c.index))));
				futures.add(runs);
			}
			final List<String> table = new ArrayList<>();
			for (int i = 0; i < geometries.size(); i++) {
				final List<Outcome> outcomes = new ArrayList<>();
				for (final Future<Outcome> f : futures.get(i)) {
					final Outcome o = f.get();
					outcomes.add(o);
					System.out.println(line(geometries.get(i), o));
					System.out.flush();
				}
				table.add(summary(geometries.get(i), outcomes));
			}
			System.out.println();
			System.out.println("| geometry | n | no correction: median / max rms px | corrected: median / max rms px | " +
				"corrected: median / max of max px | worse than none | failed | \"apply\" while worse than none |");
			System.out.println("|---|---|---|---|---|---|---|---|");
			for (final String row : table) System.out.println(row);
		}
		finally {
			pool.shutdownNow();
			delete(work);
		}
	}

	/** The first calibration of each distinct data string, in file order. */
	static List<LensCalibrationFile.Calibration> distinct(final List<LensCalibrationFile.Calibration> all) {
		final Set<String> seen = new HashSet<>();
		final List<LensCalibrationFile.Calibration> out = new ArrayList<>();
		for (final LensCalibrationFile.Calibration c : all) if (seen.add(c.dataString)) out.add(c);
		return out;
	}

	/**
	 * synth --distortion FILE#index (or {@link MontageRenderer}, see {@link #SECOND_RENDERER}), then estimate
	 * with {@link #ESTIMATE_ARGS}, both in dir (deleted afterwards).
	 */
	static Outcome run(final Path file, final LensCalibrationFile.Calibration c, final Geometry g, final int width,
		final int height, final long seed, final Path dir) throws IOException
	{
		return run(file, c, g, width, height, seed, dir, SECOND_RENDERER, ESTIMATE_ARGS);
	}

	/** A rendered montage: its project file and the true field of its tiles (distorted -> undistorted pixels). */
	static final class Montage {
		final Path project;
		final PointMap field;

		Montage(final Path project, final PointMap field) {
			this.project = project;
			this.field = field;
		}
	}

	/**
	 * synth --distortion FILE#index, or {@link MontageRenderer} through the same field (see
	 * {@link #SECOND_RENDERER}), into dir/montage; offset error 4 px. Also bench-peers' montages.
	 */
	static Montage montage(final Path file, final LensCalibrationFile.Calibration c, final Geometry g, final int width,
		final int height, final long seed, final Path dir, final boolean secondRenderer) throws IOException
	{
		if (secondRenderer) {
			// the tests' independent renderer (its own specimen, interpolation, noise, TIFF and project writer)
			// through the same field; 2x2-10 as a plain 10% grid
			final MontageRenderer.Options m = new MontageRenderer.Options();
			m.tileWidth = width;
			m.tileHeight = height;
			m.columns = g.columns;
			m.rows = g.rows;
			m.overlap = g.overlap != null ? g.overlap : 0.1;
			m.field = SynthPipeline.field(c.transform, width, height);
			m.offsetError = 4;
			m.seed = seed;
			return new Montage(MontageRenderer.render(m, dir.resolve("montage")).project, m.field);
		}
		final SynthPipeline.Options s = new SynthPipeline.Options();
		s.out = dir.resolve("montage");
		s.tile = width;
		s.tileHeight = height;
		s.columns = g.columns;
		s.rows = g.rows;
		s.overlap = g.overlap;
		s.distortion = file + "#" + c.index;
		s.offsetError = 4;
		s.seed = seed;
		s.threads = 1;
		s.texture = TEXTURE;
		final SynthPipeline.Result r = SynthPipeline.run(s);
		final MontageTruth truth = TruthFile.read(r.truthFile);
		return new Montage(r.project, SynthPipeline.trueField(truth, r.truthFile));
	}

	static Outcome run(final Path file, final LensCalibrationFile.Calibration c, final Geometry g, final int width,
		final int height, final long seed, final Path dir, final boolean secondRenderer) throws IOException
	{
		return run(file, c, g, width, height, seed, dir, secondRenderer, ESTIMATE_ARGS);
	}

	static Outcome run(final Path file, final LensCalibrationFile.Calibration c, final Geometry g, final int width,
		final int height, final long seed, final Path dir, final boolean secondRenderer, final String... estimateArgs)
		throws IOException
	{
		try {
			final Montage montage = montage(file, c, g, width, height, seed, dir, secondRenderer);
			final Path project = montage.project;
			final PointMap field = montage.field;
			final FieldError none = FieldError.of(identity(), field, width, height);
			final Path out = dir.resolve("estimate");
			final Accuracy.Run run = Accuracy.estimate(project, out, 1, estimateArgs);
			if (run.rc != 0) return new Outcome(c.index, c.id, none, null, null, run.err.trim().replace('\n', ' '));
			final Map<?, ?> result = readJson(out.resolve("result.json"));
			final Map<?, ?> nlt = (Map<?, ?>) result.get("nonlinear_transform");
			final NonLinearTransform written = NonLinearTransform.parse((String) nlt.get("data"));
			final Map<?, ?> m = (Map<?, ?>) result.get("model");
			final Object degree = m.get("degree");
			final Object after = ((Map<?, ?>) ((Map<?, ?>) result.get("residual_px")).get("after")).get("rms");
			final Object verdict = ((Map<?, ?>) result.get("verdict")).get("decision");
			final String model = m.get("type") + (degree instanceof Number ? " d=" + ((Number) degree).intValue() : "") +
				String.format(Locale.ROOT, " (overlap residual %.3f px; verdict %s)", ((Number) after).doubleValue(), verdict);
			return new Outcome(c.index, c.id, none, FieldError.of(written, field, width, height), model, null, (String) verdict);
		}
		finally {
			delete(dir);
		}
	}

	static PointMap identity() {
		return (x, y, out) -> {
			out[0] = x;
			out[1] = y;
		};
	}

	static Map<?, ?> readJson(final Path file) throws IOException {
		try {
			return (Map<?, ?>) Json.parse(new String(Files.readAllBytes(file), StandardCharsets.UTF_8));
		}
		catch (final Json.ParseException e) {
			throw new IOException(file + ": " + e.getMessage(), e);
		}
	}

	private static String line(final Geometry g, final Outcome o) {
		return String.format(Locale.ROOT, "%s,%d,%s,%.3f,%.3f,%s,%s,%s,%s", g.label, o.index, o.id, o.none.rms, o.none.max,
			o.corrected == null ? "" : String.format(Locale.ROOT, "%.3f", o.corrected.rms),
			o.corrected == null ? "" : String.format(Locale.ROOT, "%.3f", o.corrected.max), o.model == null ? "" : o.model,
			o.failure == null ? "" : "\"" + o.failure.replace('"', '\'') + "\"");
	}

	/** The table row of one geometry: medians and maxima over calibrations, and how often auto made it worse. */
	static String summary(final Geometry g, final List<Outcome> outcomes) {
		final List<Double> none = new ArrayList<>(), rms = new ArrayList<>(), max = new ArrayList<>();
		int worse = 0, failed = 0, applied = 0;
		for (final Outcome o : outcomes) {
			none.add(o.none.rms);
			if (o.corrected == null) {
				failed++;
				continue;
			}
			rms.add(o.corrected.rms);
			max.add(o.corrected.max);
			if (o.worse()) worse++;
			if (o.appliedWorse()) applied++;
		}
		return String.format(Locale.ROOT, "| %s | %d | %s | %s | %s | %d of %d | %d | %d |", g.label, outcomes.size(), pair(none),
			pair(rms), pair(max), worse, outcomes.size() - failed, failed, applied);
	}

	private static String pair(final List<Double> v) {
		if (v.isEmpty()) return "-";
		return String.format(Locale.ROOT, "%.3f / %.3f", median(v), v.stream().mapToDouble(Double::doubleValue).max()
			.getAsDouble());
	}

	static double median(final List<Double> v) {
		final double[] s = v.stream().mapToDouble(Double::doubleValue).sorted().toArray();
		return s.length % 2 == 1 ? s[s.length / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
	}

	static void delete(final Path dir) throws IOException {
		if (!Files.exists(dir)) return;
		try (Stream<Path> s = Files.walk(dir)) {
			for (final Path p : (Iterable<Path>) s.sorted(Comparator.reverseOrder())::iterator) Files.deleteIfExists(p);
		}
	}
}
