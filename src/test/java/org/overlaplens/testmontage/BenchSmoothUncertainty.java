package org.overlaplens.testmontage;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.overlaplens.io.TruthFile;
import org.overlaplens.model.FieldError;
import org.overlaplens.pipeline.SynthPipeline;
import org.overlaplens.trakem2.NonLinearTransform;

/**
 * Benchmark (not a unit test) of issue 28's smooth-field bullet: is the stated correction uncertainty of
 * {@code --model smooth} honest? Per case synth renders a montage (division model of K, or a real calibration
 * field), {@code estimate --model smooth --tile-model translation} fits it, and the written correction is judged
 * against the true field over the whole tile modulo an affine ({@link FieldError}, 41 x 41); z = that error over
 * result.json's correction_uncertainty_px (max over max, rms over rms). An honest uncertainty keeps the max z
 * below 3 (the verdict's factor).
 * <p>
 * Args: cases, each {@code k=K|cal=N,layout=CxR[,overlap=F],tile=PX,seed=S} (cal: the N-th calibration of
 * ../shared/data/render-lens-calibrations/calibrations.json); -Dbench.args: extra estimate options.
 */
public final class BenchSmoothUncertainty {

	private BenchSmoothUncertainty() {}

	public static void main(final String[] args) throws Exception {
		System.out.println("case,inliers,lambda_rel,err_rms_px,err_max_px,se_rms_px,se_max_px,z_rms_before,z_max_before,unc_rms_px," +
			"unc_max_px,z_rms,z_max,correction_max_px,verdict");
		final List<Double> zs = new ArrayList<>(), before = new ArrayList<>();
		for (final String a : args) {
			final SynthPipeline.Options s = new SynthPipeline.Options();
			for (final String kv : a.split(",")) {
				final String[] p = kv.split("=");
				switch (p[0]) {
				case "k": s.k = Double.parseDouble(p[1]); break;
				case "cal": s.distortion = BenchFields.CALIBRATIONS + "#" + p[1]; break;
				case "layout": s.columns = Integer.parseInt(p[1].split("x")[0]); s.rows = Integer.parseInt(p[1].split("x")[1]); break;
				case "overlap": s.overlap = Double.parseDouble(p[1]); break;
				case "tile": s.tile = Integer.parseInt(p[1]); break;
				case "seed": s.seed = Long.parseLong(p[1]); break;
				default: throw new IllegalArgumentException(kv);
				}
			}
			final Path dir = Files.createTempDirectory("bench-smooth");
			try {
				s.out = dir.resolve("montage");
				s.offsetError = 4;
				s.threads = 1;
				final SynthPipeline.Result r = SynthPipeline.run(s);
				final org.overlaplens.model.PointMap truth = SynthPipeline.trueField(TruthFile.read(r.truthFile), r.truthFile);
				final Path out = dir.resolve("estimate");
				final List<String> extra = new ArrayList<>(List.of("--model", "smooth", "--tile-model", "translation"));
				for (final String e : BenchFields.ESTIMATE_ARGS) extra.add(e);
				final Accuracy.Run run = Accuracy.estimate(r.project, out, 1, extra.toArray(new String[0]));
				if (run.rc != 0) {
					System.out.println(a.replace(',', ' ') + ",failed: " + run.err.trim().replace('\n', ' '));
					continue;
				}
				final Map<?, ?> result = BenchFields.readJson(out.resolve("result.json"));
				final NonLinearTransform written = NonLinearTransform.parse((String) ((Map<?, ?>) result.get(
					"nonlinear_transform")).get("data"));
				final int h = s.tileHeight != null ? s.tileHeight : s.tile;
				final FieldError e = FieldError.of(written, truth, s.tile, h);
				final Map<?, ?> u = (Map<?, ?>) result.get("correction_uncertainty_px");
				final Map<?, ?> v = (Map<?, ?>) result.get("verdict");
				final Map<?, ?> be = (Map<?, ?>) ((Map<?, ?>) result.get("model")).get("bending_energy");
				final double ur = num(u.get("rms")), um = num(u.get("max"));
				final double sr = u.containsKey("standard_error_rms") ? num(u.get("standard_error_rms")) : ur;
				final double sm = u.containsKey("standard_error_max") ? num(u.get("standard_error_max")) : um;
				zs.add(e.max / um);
				before.add(e.max / sm);
				System.out.printf(Locale.ROOT, "%s,%s,%.0e,%.3f,%.3f,%.3f,%.3f,%.2f,%.2f,%.3f,%.3f,%.2f,%.2f,%.3f,%s%n", a
					.replace(',', ' '), ((Map<?, ?>) result.get("matches")).get("inliers"), num(be.get("lambda_relative")), e.rms,
					e.max, sr, sm, e.rms / sr, e.max / sm, ur, um, e.rms / ur, e.max / um, num(v.get("correction_max_px")), v
						.get("decision"));
				System.out.flush();
			}
			finally {
				BenchFields.delete(dir);
			}
		}
		summary("standard error alone (before)", before);
		summary("with the penalty's bias (after)", zs);
	}

	private static void summary(final String what, final List<Double> zs) {
		zs.sort(null);
		if (!zs.isEmpty()) System.out.printf(Locale.ROOT, "# z_max, %s, over %d cases: median %.2f, largest %.2f, above 3: " +
			"%d%n", what, zs.size(), zs.get(zs.size() / 2), zs.get(zs.size() - 1), zs.stream().filter(z -> z > 3).count());
	}

	private static double num(final Object o) {
		return ((Number) o).doubleValue();
	}
}
