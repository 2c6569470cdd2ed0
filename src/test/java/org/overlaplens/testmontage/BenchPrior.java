package org.overlaplens.testmontage;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.overlaplens.io.LensCalibrationFile;
import org.overlaplens.model.FieldError;
import org.overlaplens.pipeline.PriorFile;
import org.overlaplens.trakem2.NonLinearTransform;

/**
 * Benchmark of {@code estimate --prior} (issue 30 item 3), run by {@code scripts/bench-fields.sh prior ...}: a
 * montage rendered by synth through a real calibration's field (the truth), estimated with its defaults and with three
 * priors written as TrakEM2 data string files - the same calibration ("same"), the same with every coefficient NN%
 * larger ("driftNN", e.g. drift5: modulo the affine the whole field, radial terms included, 5% stronger) and the next
 * distinct calibration of the file ("other": another camera); {@code -Dbench.priors=none,same,drift5,other} (the
 * default) picks them. Whole-tile error of the written correction against the truth
 * (41 x 41 grid, modulo affine), the prior alone's, and the verdict.
 * <p>
 * Args: [calibrations=3] [tile=640x540] [geometries=2x2-10,3x3-20] [file=CALIBRATIONS]
 */
public final class BenchPrior {

	/** {@code -Dbench.priors}: which priors, of none, same, driftNN (every coefficient NN% larger), other. */
	static final String[] KINDS = System.getProperty("bench.priors", "none,same,drift5,other").split(",");

	/**
	 * "Worse than the prior alone" beyond this (px): the written correction is corrected.xml's NonLinearTransform,
	 * refitted to the correction modulo affine, which differs from the prior's exact polynomial by up to 0.003 px
	 * where the prior is kept unchanged (measured: same prior, 2x2 and 3x3).
	 */
	static final double WORSE_TOLERANCE_PX = 0.005;

	private BenchPrior() {}

	public static void main(final String[] args) throws Exception {
		final Path file = args.length > 3 ? Paths.get(args[3]) : BenchFields.CALIBRATIONS;
		if (!Files.isRegularFile(file)) {
			System.out.println("# skipped: " + file + " is absent (the real lens calibrations of ../shared)");
			return;
		}
		final List<LensCalibrationFile.Calibration> all = BenchFields.distinct(LensCalibrationFile.read(file));
		final int count = Math.min(args.length > 0 ? Integer.parseInt(args[0]) : 3, all.size());
		final String[] size = (args.length > 1 ? args[1] : "640x540").split("x");
		final int w = Integer.parseInt(size[0]), h = Integer.parseInt(size[1]);
		final List<BenchFields.Geometry> geometries = new ArrayList<>();
		for (final String g : (args.length > 2 ? args[2] : "2x2-10,3x3-20").split(",")) geometries.add(BenchFields.Geometry
			.of(g.trim()));
		System.out.printf(Locale.ROOT, "# %s: %d of %d distinct fields, %dx%d px tiles, synth --offset-error 4 --seed 1; " +
			"estimate (defaults) --threads 1 [--prior FILE]%n", file, count, all.size(), w, h);
		System.out.println("geometry,calibration,prior,none_rms_px,prior_alone_rms_px,rms_px,max_px,decision,deviation_max_px");
		final Map<String, List<double[]>> stats = new LinkedHashMap<>();
		final Map<String, Map<String, Integer>> decisions = new LinkedHashMap<>();
		final Path work = Files.createTempDirectory("bench-prior");
		try {
			for (final BenchFields.Geometry g : geometries) for (int i = 0; i < count; i++) {
				final LensCalibrationFile.Calibration c = all.get(i), other = all.get((i + 1) % all.size());
				final Path dir = work.resolve(g.label + "-" + c.index);
				final BenchFields.Montage m = BenchFields.montage(file, c, g, w, h, 1, dir, false);
				final FieldError none = FieldError.of(BenchFields.identity(), m.field, w, h);
				for (final String kind : KINDS) {
					final List<String> extra = new ArrayList<>();
					double alone = Double.NaN;
					if (!kind.equals("none")) {
						final NonLinearTransform t = kind.equals("other") ? other.transform : kind.startsWith("drift") ? scaled(
							c.transform, 1 + Integer.parseInt(kind.substring(5)) / 100.0) : c.transform;
						final Path prior = dir.resolve(kind + ".txt");
						Files.write(prior, t.format().getBytes(StandardCharsets.UTF_8));
						extra.add("--prior");
						extra.add(prior.toString());
						alone = FieldError.of(PriorFile.read(prior.toString()).onTile(w, h).polynomial, m.field, w, h).rms;
					}
					final Path out = dir.resolve("estimate-" + kind);
					final Accuracy.Run run = Accuracy.estimate(m.project, out, 1, extra.toArray(new String[0]));
					final String key = g.label + " " + kind;
					if (run.rc != 0) {
						System.out.printf(Locale.ROOT, "%s,%d,%s,%.3f,,,,failed: %s,%n", g.label, c.index, kind, none.rms, run.err
							.trim().replace('\n', ' '));
						continue;
					}
					final Map<?, ?> result = BenchFields.readJson(out.resolve("result.json"));
					final NonLinearTransform written = NonLinearTransform.parse((String) ((Map<?, ?>) result.get(
						"nonlinear_transform")).get("data"));
					final FieldError e = FieldError.of(written, m.field, w, h);
					final String d = String.valueOf(((Map<?, ?>) result.get("verdict")).get("decision"));
					final Object p = result.get("prior");
					final Object dev = p instanceof Map ? ((Map<?, ?>) p).get("deviation_max_px") : null;
					System.out.printf(Locale.ROOT, "%s,%d,%s,%.3f,%s,%.3f,%.3f,%s,%s%n", g.label, c.index, kind, none.rms,
						Double.isNaN(alone) ? "" : String.format(Locale.ROOT, "%.3f", alone), e.rms, e.max, d, dev == null ? "" :
							String.format(Locale.ROOT, "%.3f", ((Number) dev).doubleValue()));
					System.out.flush();
					stats.computeIfAbsent(key, x -> new ArrayList<>()).add(new double[] { e.rms, alone, none.rms });
					decisions.computeIfAbsent(key, x -> new LinkedHashMap<>()).merge(d, 1, Integer::sum);
				}
				BenchFields.delete(dir);
			}
		}
		finally {
			BenchFields.delete(work);
		}
		System.out.println();
		System.out.println("| geometry, prior | n | corrected: median / max rms px | prior alone: median / max rms px | " +
			"worse than the prior alone | verdicts |");
		System.out.println("|---|---|---|---|---|---|");
		for (final Map.Entry<String, List<double[]>> s : stats.entrySet()) {
			final List<Double> rms = new ArrayList<>(), alone = new ArrayList<>();
			int worse = 0;
			for (final double[] v : s.getValue()) {
				rms.add(v[0]);
				if (!Double.isNaN(v[1])) {
					alone.add(v[1]);
					if (v[0] > v[1] + WORSE_TOLERANCE_PX) worse++;
				}
			}
			System.out.printf(Locale.ROOT, "| %s | %d | %s | %s | %s | %s |%n", s.getKey(), rms.size(), pair(rms), pair(alone),
				alone.isEmpty() ? "-" : worse + " of " + alone.size(), decisions.get(s.getKey()));
		}
	}

	/** Every coefficient times f: modulo an affine, the whole field f times as strong. */
	static NonLinearTransform scaled(final NonLinearTransform t, final double f) {
		final double[][] b = t.beta();
		for (final double[] r : b) {
			r[0] *= f;
			r[1] *= f;
		}
		return new NonLinearTransform(t.degree(), b, t.normMean(), t.normVar(), t.width(), t.height());
	}

	private static String pair(final List<Double> v) {
		if (v.isEmpty()) return "-";
		return String.format(Locale.ROOT, "%.3f / %.3f", BenchFields.median(v), v.stream().mapToDouble(Double::doubleValue)
			.max().getAsDouble());
	}

}
