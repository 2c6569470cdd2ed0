package org.overlaplens.testmontage;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.overlaplens.io.LensCalibrationFile;
import org.overlaplens.io.TruthFile;
import org.overlaplens.model.FieldError;
import org.overlaplens.model.PointMap;
import org.overlaplens.pipeline.SynthPipeline;
import org.overlaplens.trakem2.NonLinearTransform;

/**
 * Benchmark (not a unit test), run by scripts/bench-peers.sh (issue 26 item 3): TrakEM2's own lens correction
 * ({@code lenscorrection.DistortionCorrectionTask.run}, driven headless by scripts/peers/TrakEM2LensCorrection.java
 * in a child JVM on ../shared/trakem2's class path) against ours ({@code estimate} with its default model and with
 * {@code --model auto}, and both with {@code --features mpicbg} where mpicbg is on the class path) on the same montages: synth's radial ground truth (its default division model, 2x2) and
 * the real-field geometries of bench-fields (3x3 @ 20%, the report's 2x2 @ 10%, and 3x3 @ 50%, nearer the
 * calibration series TrakEM2's lens correction was made for; through real TEMCA calibrations).
 * Every correction is judged as bench-fields judges (its {@link FieldError}: over the whole tile, 41 x 41 grid,
 * modulo the least-squares affine, against the known field); times are wall and process CPU seconds, one thread.
 * <p>
 * Args: [cases=radial,3x3-20,2x2-10,3x3-50] [calibrations=2] [tile=1280x1080]. System properties:
 * peers.classpath (the child's class path, required), peers.source (the driver's source), peers.java (the java launcher),
 * peers.trakem2=false (our rows only), peers.maxOctaveSize (TrakEM2's SIFT size limit; default: its own, 1600 px
 * in ../shared's build), peers.trakem2.configs (TrakEM2 runs per montage, separated by '|', each a space-separated
 * list of the driver's KEY=VALUE overrides, e.g. "|dimension=3|lambda=0.1"; empty: its dialog's defaults),
 * peers.ours=all|auto|none (which of our rows), bench.texture (synth --texture: real EM texture).
 * Besides the whole tile, each correction is also judged inside the overlap frame only (the tile's border band as
 * wide as the overlap, where matches are: modulo an affine fitted there), and TrakEM2's own overlap residual
 * (the mean match distance its log reports, before and after its correction) is noted.
 */
public final class BenchPeers {

	private BenchPeers() {}

	/** One correction's outcome on one montage. */
	static final class Score {
		final String who;
		final FieldError error;
		double[] frame;
		/** The correction judged (null for none and failures). */
		PointMap map;
		final double wall, cpu;
		final String note;

		Score(final String who, final FieldError error, final double wall, final double cpu, final String note) {
			this.who = who;
			this.error = error;
			this.wall = wall;
			this.cpu = cpu;
			this.note = note;
		}
	}

	public static void main(final String[] args) throws Exception {
		final List<String> cases = Arrays.asList((args.length > 0 ? args[0] : "radial,3x3-20,2x2-10,3x3-50").split(","));
		final int count = args.length > 1 ? Integer.parseInt(args[1]) : 2;
		final String[] size = (args.length > 2 ? args[2] : "1280x1080").split("x");
		final int width = Integer.parseInt(size[0]), height = size.length > 1 ? Integer.parseInt(size[1]) : width;
		final String cp = System.getProperty("peers.classpath");
		if (cp == null || cp.isEmpty()) {
			System.out.println("# skipped: no peers.classpath (../shared/trakem2 absent?)");
			return;
		}
		final Path file = BenchFields.CALIBRATIONS;
		final List<LensCalibrationFile.Calibration> calibrations = Files.isRegularFile(file) ? BenchFields.distinct(
			LensCalibrationFile.read(file)) : new ArrayList<>();
		System.out.printf(Locale.ROOT, "# %dx%d px tiles, offset error 4 px, seed 1; ours: estimate --threads 1 (default " +
			"model, --model auto, and --features mpicbg where mpicbg is on the class path); TrakEM2: DistortionCorrectionTask.run, its defaults, tiles in place, 1 SIFT thread; " +
			"%d cores, load %s%n", width, height, Runtime.getRuntime().availableProcessors(), load());
		System.out.println("case,calibration,who,rms_px,max_px,wall_s,cpu_s,note");
		final List<String[]> rows = new ArrayList<>();
		final Path work = Files.createTempDirectory("bench-peers");
		try {
			for (final String name : cases) {
				final boolean radial = name.equals("radial");
				if (!radial && calibrations.isEmpty()) {
					System.out.println("# " + name + " skipped: " + file + " is absent");
					continue;
				}
				for (int i = 0; i < (radial ? 1 : Math.min(count, calibrations.size())); i++) {
					final Path dir = work.resolve(name + "-" + i);
					final BenchFields.Montage m = radial ? radial(width, height, dir) : BenchFields.montage(file, calibrations
						.get(i), BenchFields.Geometry.of(name), width, height, 1, dir, false);
					final String label = radial ? "-" : Integer.toString(calibrations.get(i).index);
					final List<Score> scores = new ArrayList<>();
					scores.add(new Score("none", FieldError.of(BenchFields.identity(), m.field, width, height), 0, 0, ""));
					scores.get(0).frame = frame(BenchFields.identity(), m.field, width, height, radial ? 0.1 : BenchFields
						.Geometry.of(name).overlap == null ? 0.1 : BenchFields.Geometry.of(name).overlap);
					final String ourRows = System.getProperty("peers.ours", "all");
					if (ourRows.equals("all")) scores.add(ours(m, dir.resolve("ours"), width, height,
						"ours (default model)"));
					if (!ourRows.equals("none")) scores.add(ours(m, dir.resolve("auto"), width, height,
						"ours --model auto", "--model", "auto"));
					if (ourRows.equals("all") && org.overlaplens.sift.MpicbgSift.available()) {
						scores.add(ours(m, dir.resolve("mpicbg"), width, height, "ours --features mpicbg", "--features",
							"mpicbg"));
						scores.add(ours(m, dir.resolve("auto-mpicbg"), width, height, "ours --model auto --features mpicbg",
							"--model", "auto", "--features", "mpicbg"));
					}
					if (!"false".equals(System.getProperty("peers.trakem2")))
						for (final String config : System.getProperty("peers.trakem2.configs", "").split("\\|", -1))
							scores.add(trakem2(m, cp, width, height, config.trim()));
					final double band = radial ? 0.1 : BenchFields.Geometry.of(name).overlap == null ? 0.1 : BenchFields
						.Geometry.of(name).overlap;
					for (final Score s : scores) {
						if (s.frame == null && s.map != null) s.frame = frame(s.map, m.field, width, height, band);
						System.out.printf(Locale.ROOT, "%s,%s,%s,%s,%s,%.1f,%.1f,\"%s\"%n", name, label, s.who, s.error == null ?
							"" : String.format(Locale.ROOT, "%.3f", s.error.rms), s.error == null ? "" : String.format(Locale.ROOT,
								"%.3f", s.error.max), s.wall, s.cpu, s.note.replace('"', '\''));
						rows.add(new String[] { name, label, s.who, s.error == null ? "failed" : String.format(Locale.ROOT,
							"%.3f / %.3f", s.error.rms, s.error.max), s.frame == null ? "-" : String.format(Locale.ROOT,
								"%.3f / %.3f", s.frame[0], s.frame[1]), s.who.equals("none") ? "-" : String.format(Locale.ROOT,
								"%.1f / %.1f", s.wall, s.cpu) });
					}
					System.out.flush();
					BenchFields.delete(dir);
				}
			}
			System.out.println();
			System.out.println("| montage | calibration | correction | whole-tile error rms / max px | in the overlap " +
				"frame rms / max px | wall / CPU s |");
			System.out.println("|---|---|---|---|---|---|");
			for (final String[] r : rows) System.out.println("| " + String.join(" | ", r) + " |");
			System.out.println("# load at the end " + load());
		}
		finally {
			BenchFields.delete(work);
		}
	}

	/** synth's radial ground truth: its defaults (2x2, the division model with K for the tile) at this tile size. */
	static BenchFields.Montage radial(final int width, final int height, final Path dir) throws IOException {
		final SynthPipeline.Options s = new SynthPipeline.Options();
		s.out = dir.resolve("montage");
		s.tile = width;
		s.tileHeight = height;
		s.offsetError = 4;
		s.seed = 1;
		s.threads = 1;
		s.texture = BenchFields.TEXTURE;
		final SynthPipeline.Result r = SynthPipeline.run(s);
		return new BenchFields.Montage(r.project, SynthPipeline.trueField(TruthFile.read(r.truthFile), r.truthFile));
	}

	/** Our estimate, its written correction (result.json's nonlinear_transform, what corrected.xml gets) judged. */
	static Score ours(final BenchFields.Montage m, final Path out, final int width, final int height, final String who,
		final String... extra) throws IOException
	{
		final long cpu0 = cpuNanos(), t0 = System.nanoTime();
		final Accuracy.Run run = Accuracy.estimate(m.project, out, 1, extra);
		final double wall = (System.nanoTime() - t0) * 1e-9, cpu = (cpuNanos() - cpu0) * 1e-9;
		if (run.rc != 0) return new Score(who, null, wall, cpu, run.err.trim().replace('\n', ' '));
		final Map<?, ?> result = BenchFields.readJson(out.resolve("result.json"));
		final NonLinearTransform written = NonLinearTransform.parse((String) ((Map<?, ?>) result.get(
			"nonlinear_transform")).get("data"));
		final Map<?, ?> model = (Map<?, ?>) result.get("model");
		final String note = model.get("type") + (model.get("degree") instanceof Number ? " d=" + ((Number) model.get(
			"degree")).intValue() : "") + ", verdict " + ((Map<?, ?>) result.get("verdict")).get("decision");
		final Score score = new Score(who, FieldError.of(written, m.field, width, height), wall, cpu, note);
		score.map = written;
		return score;
	}

	/**
	 * The error inside the overlap frame only: grid points (41 x 41) within band x width or band x height of the
	 * tile's border (where any tile of a grid montage has its overlaps, so where the matches lie), modulo the
	 * least-squares affine fitted on those points; {rms, max} px.
	 */
	static double[] frame(final PointMap correction, final PointMap truth, final int width, final int height,
		final double band)
	{
		final List<double[]> p = new ArrayList<>(), d = new ArrayList<>();
		final double[] a = new double[2], b = new double[2];
		for (final double[] q : FieldError.grid(width, height, FieldError.GRID)) {
			final double bx = band * (width - 1), by = band * (height - 1);
			if (q[0] > bx && q[0] < width - 1 - bx && q[1] > by && q[1] < height - 1 - by) continue;
			correction.apply(q[0], q[1], a);
			truth.apply(q[0], q[1], b);
			p.add(q);
			d.add(new double[] { a[0] - b[0], a[1] - b[1] });
		}
		final double[][] pts = p.toArray(new double[0][]), v = d.toArray(new double[0][]);
		final double[][] affine = FieldError.affineFit(pts, v);
		double s = 0, max = 0;
		for (int i = 0; i < pts.length; i++) {
			final double r = Math.hypot(v[i][0] - FieldError.evaluate(affine[0], pts[i]), v[i][1] - FieldError.evaluate(
				affine[1], pts[i]));
			s += r * r;
			max = Math.max(max, r);
		}
		return new double[] { Math.sqrt(s / pts.length), max };
	}

	/** TrakEM2's lens correction in a child JVM; its NonLinearTransform read back by ours (checked at 9 points). */
	static Score trakem2(final BenchFields.Montage m, final String cp, final int width, final int height,
		final String config) throws IOException, InterruptedException
	{
		final String who = "TrakEM2 DistortionCorrectionTask" + (config.isEmpty() ? "" : " " + config);
		// a fresh copy of the montage for every run: TrakEM2 writes its mipmaps and state into the project's folder,
		// and a second run on the same folder fails to open it
		final Path source = m.project.getParent(), copy = Files.createTempDirectory(source.getParent(), "trakem2-");
		try (java.util.stream.Stream<Path> files = Files.list(source)) {
			for (final Path f : (Iterable<Path>) files::iterator) if (Files.isRegularFile(f)) Files.copy(f, copy.resolve(
				f.getFileName()));
		}
		final Path project = copy.resolve(m.project.getFileName());
		final List<String> cmd = new ArrayList<>(Arrays.asList(System.getProperty("peers.java", "java"), "-Xmx3g",
			"-Djava.awt.headless=true", "--add-opens", "java.desktop/javax.swing=ALL-UNNAMED", "--add-opens",
			"java.base/java.io=ALL-UNNAMED", "--add-opens", "java.base/java.lang=ALL-UNNAMED", "--add-opens",
			"java.base/java.util=ALL-UNNAMED", "--add-opens", "java.desktop/java.awt=ALL-UNNAMED", "-cp", cp, System
				.getProperty("peers.source", "scripts/peers/TrakEM2LensCorrection.java"), project.toString(), "threads=1"));
		if (System.getProperty("peers.maxOctaveSize") != null) cmd.add("maxOctaveSize=" + System.getProperty(
			"peers.maxOctaveSize"));
		if (!config.isEmpty()) cmd.addAll(Arrays.asList(config.split("[\\s,]+")));
		final Process p = new ProcessBuilder(cmd).redirectErrorStream(true).start();
		String data = null, params = "", epsilon = "", render = "";
		double seconds = Double.NaN, cpu = Double.NaN;
		final List<double[]> points = new ArrayList<>();
		final StringBuilder tail = new StringBuilder();
		try (BufferedReader r = new BufferedReader(new InputStreamReader(p.getInputStream(), StandardCharsets.UTF_8))) {
			for (String line; (line = r.readLine()) != null;) {
				if (line.startsWith("PEER data ")) data = line.substring(10).trim();
				else if (line.startsWith("PEER params ")) params = line.substring(12);
				else if (line.startsWith("PEER seconds ")) seconds = Double.parseDouble(line.substring(13).trim());
				else if (line.startsWith("PEER epsilon ")) epsilon = line.substring(13).trim();
				else if (line.startsWith("PEER render ")) render = line.substring(12).trim();
				else if (line.startsWith("PEER cpu ")) cpu = Double.parseDouble(line.substring(9).trim());
				else if (line.startsWith("PEER point ")) points.add(Arrays.stream(line.substring(11).trim().split(" "))
					.mapToDouble(Double::parseDouble).toArray());
				else if (line.startsWith("PEER failure ")) tail.append(line.substring(13));
				else if (tail.length() < 400 && (line.contains("Exception") || line.contains("Error:"))) tail.append(line)
					.append(' ');
			}
		}
		final int rc = p.waitFor();
		if (rc != 0 || data == null) return new Score(who, null, seconds, cpu, "rc " + rc + ": " + tail);
		final NonLinearTransform theirs = NonLinearTransform.parse(data);
		double reading = 0;
		final double[] o = new double[2];
		for (final double[] q : points) {
			theirs.apply(q[0], q[1], o);
			reading = Math.max(reading, Math.hypot(o[0] - q[2], o[1] - q[3]));
		}
		if (points.isEmpty() || reading > 1e-3) throw new IllegalStateException("our reading of TrakEM2's " +
			"NonLinearTransform differs from TrakEM2's mapping by " + reading + " px");
		final String[] e = epsilon.split(" ");
		final Score score = new Score(who, FieldError.of(theirs, m.field, width, height), seconds, cpu, String.format(
			Locale.ROOT, "its mapping read back within %.1e px; its render transform = it then the patch affine within " +
				"%s px; its overlap residual (mean match distance) %s px before, %s px after %s iterations; %s", reading,
			render, e[0], e.length > 1 ? e[1] : "?", e.length > 2 ? e[2] : "?", params));
		score.map = theirs;
		return score;
	}

	private static long cpuNanos() {
		final java.lang.management.OperatingSystemMXBean os = java.lang.management.ManagementFactory
			.getOperatingSystemMXBean();
		return os instanceof com.sun.management.OperatingSystemMXBean ? ((com.sun.management.OperatingSystemMXBean) os)
			.getProcessCpuTime() : 0;
	}

	private static String load() {
		try {
			return new String(Files.readAllBytes(Paths.get("/proc/loadavg")), StandardCharsets.US_ASCII).trim();
		}
		catch (final IOException e) {
			return "unknown";
		}
	}
}
