// TrakEM2's own lens correction, headless, for scripts/bench-peers.sh (run by Java's source launcher in a child
// JVM whose class path holds ../shared/trakem2/jars and the Maven Central artifacts that its README lists; it is
// no part of the plugin's build). Opens a TrakEM2 project, runs lenscorrection.DistortionCorrectionTask.run (the
// code behind "Lens correction" on a selection, without its dialogs) on every patch of the first layer, the first
// patch fixed (the dialog's "active" patch), with the values its dialogs show by default
// (DistortionCorrectionTask.CorrectDistortionFromSelectionParam as constructed) except "tiles are roughly in
// place", ticked, and any KEY=VALUE given. Prints the NonLinearTransform it appended to the patches, its mapping at
// a few points (so the caller can check its reading of the data string), how far the patch's full transform
// (what TrakEM2 renders with: Patch.getFullCoordinateTransform) is from "the appended transform, then the
// patch's affine" at those points, TrakEM2's own overlap residual before and after (the mean match distance its
// log reports: "0: epsilon" and the last "i: epsilon") and the wall and CPU seconds of the task (SIFT, matching,
// fit, applying with mipmaps).
//   java -cp CP TrakEM2LensCorrection.java PROJECT.xml [KEY=VALUE ...]
//   keys: threads (1), dimension (power_of_polynomial_kernel), lambda, maxOctaveSize, minOctaveSize, fdSize,
//         steps, rod, maxEpsilon, minInlierRatio, minNumInliers, expected, desired (model index: 0 translation,
//         1 rigid, 2 similarity, 3 affine), inPlace (true), multipleHypotheses, rejectIdentity
import java.io.OutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import ini.trakem2.ControlWindow;
import ini.trakem2.Project;
import ini.trakem2.display.Displayable;
import ini.trakem2.display.Layer;
import ini.trakem2.display.Patch;
import lenscorrection.DistortionCorrectionTask;
import lenscorrection.DistortionCorrectionTask.CorrectDistortionFromSelectionParam;
import mpicbg.trakem2.transform.CoordinateTransform;

public final class TrakEM2LensCorrection {

	public static void main(final String[] args) throws Exception {
		final String xml = args[0];
		final CorrectDistortionFromSelectionParam p = new CorrectDistortionFromSelectionParam();
		p.firstLayerIndex = 0;
		p.lastLayerIndex = 0;
		p.tilesAreInPlace = true;
		p.maxNumThreadsSift = 1;
		for (int i = 1; i < args.length; i++) set(p, args[i]);
		// TrakEM2 logs its overlap residual per iteration ("i: epsilon = e"); keep the first and the last
		final double[] epsilon = { Double.NaN, Double.NaN, -1 };
		final Pattern eps = Pattern.compile("^(\\d+): epsilon = (\\S+)");
		final PrintStream out = System.out;
		System.setOut(new PrintStream(new OutputStream() {
			final StringBuilder line = new StringBuilder();
			@Override public void write(final int b) {
				out.write(b);
				if (b != '\n') { line.append((char) b); return; }
				final Matcher m = eps.matcher(line.toString().trim());
				if (m.find()) {
					final int it = Integer.parseInt(m.group(1));
					final double e = Double.parseDouble(m.group(2));
					if (it == 0) epsilon[0] = e;
					epsilon[1] = e;
					epsilon[2] = it;
				}
				line.setLength(0);
			}
		}, true, StandardCharsets.UTF_8.name()));
		ControlWindow.setGUIEnabled(false);
		final Project project = Project.openFSProject(xml, false);
		if (project == null) throw new IllegalStateException("TrakEM2 could not open " + xml);
		final Layer layer = project.getRootLayerSet().getLayer(0);
		final List<Patch> patches = new ArrayList<>();
		for (final Displayable d : layer.getDisplayables(Patch.class)) patches.add((Patch) d);
		out.printf(Locale.ROOT, "PEER params sift.maxOctaveSize=%d minOctaveSize=%d fdSize=%d steps=%d rod=%.2f " +
			"maxEpsilon=%.1f minInlierRatio=%.2f minNumInliers=%d expected=%d desired=%d inPlace=%b dimension=%d " +
			"lambda=%g tiles=%d%n", p.sift.maxOctaveSize, p.sift.minOctaveSize, p.sift.fdSize, p.sift.steps, p.rod,
			p.maxEpsilon, p.minInlierRatio, p.minNumInliers, p.expectedModelIndex, p.desiredModelIndex,
			p.tilesAreInPlace, p.dimension, p.lambda, patches.size());
		final long t0 = System.nanoTime(), cpu0 = cpuNanos();
		DistortionCorrectionTask.run(p, patches, patches.get(0), layer);
		final double seconds = (System.nanoTime() - t0) * 1e-9, cpu = (cpuNanos() - cpu0) * 1e-9;
		System.out.flush();
		final Patch first = patches.get(0);
		final CoordinateTransform ct = first.getCoordinateTransform();
		if (ct == null) {
			out.println("PEER failure no lens model found");
			System.exit(3);
		}
		out.println("PEER class " + ct.getClass().getName());
		out.println("PEER data " + ct.toDataString());
		final int w = first.getOWidth(), h = first.getOHeight();
		// what TrakEM2 renders with: the lens transform, minus its bounding box's origin, then the patch's affine
		final CoordinateTransform full = first.getFullCoordinateTransform();
		final java.awt.Rectangle box = first.getCoordinateTransformBoundingBox();
		final java.awt.geom.AffineTransform affine = first.getAffineTransform();
		double render = 0;
		for (int j = 0; j < 3; j++)
			for (int i = 0; i < 3; i++) {
				final double[] q = { i * (w - 1) / 2.0, j * (h - 1) / 2.0 };
				final double[] m = ct.apply(q.clone());
				out.printf(Locale.ROOT, "PEER point %.17g %.17g %.17g %.17g%n", q[0], q[1], m[0], m[1]);
				final double[] f = full.apply(q.clone());
				final double[] a = { m[0] - box.x, m[1] - box.y };
				affine.transform(a, 0, a, 0, 1);
				render = Math.max(render, Math.hypot(f[0] - a[0], f[1] - a[1]));
			}
		out.printf(Locale.ROOT, "PEER render %.3g%n", render);
		out.printf(Locale.ROOT, "PEER epsilon %.6g %.6g %d%n", epsilon[0], epsilon[1], (int) epsilon[2]);
		out.printf(Locale.ROOT, "PEER seconds %.3f%n", seconds);
		out.printf(Locale.ROOT, "PEER cpu %.3f%n", cpu);
		out.flush();
		System.exit(0);
	}

	private static void set(final CorrectDistortionFromSelectionParam p, final String kv) {
		final int eq = kv.indexOf('=');
		if (eq < 0) throw new IllegalArgumentException("expected KEY=VALUE, not " + kv);
		final String k = kv.substring(0, eq), v = kv.substring(eq + 1);
		switch (k) {
			case "threads": p.maxNumThreadsSift = Integer.parseInt(v); break;
			case "dimension": p.dimension = Integer.parseInt(v); break;
			case "lambda": p.lambda = Double.parseDouble(v); break;
			case "maxOctaveSize": p.sift.maxOctaveSize = Integer.parseInt(v); break;
			case "minOctaveSize": p.sift.minOctaveSize = Integer.parseInt(v); break;
			case "fdSize": p.sift.fdSize = Integer.parseInt(v); break;
			case "steps": p.sift.steps = Integer.parseInt(v); break;
			case "rod": p.rod = Float.parseFloat(v); break;
			case "maxEpsilon": p.maxEpsilon = Float.parseFloat(v); break;
			case "minInlierRatio": p.minInlierRatio = Float.parseFloat(v); break;
			case "minNumInliers": p.minNumInliers = Integer.parseInt(v); break;
			case "expected": p.expectedModelIndex = Integer.parseInt(v); break;
			case "desired": p.desiredModelIndex = Integer.parseInt(v); break;
			case "inPlace": p.tilesAreInPlace = Boolean.parseBoolean(v); break;
			case "multipleHypotheses": p.multipleHypotheses = Boolean.parseBoolean(v); break;
			case "rejectIdentity": p.rejectIdentity = Boolean.parseBoolean(v); break;
			default: throw new IllegalArgumentException("unknown key " + k);
		}
	}

	/** CPU time of the whole JVM (all threads, GC included): fairer than wall time on a busy machine. */
	static long cpuNanos() {
		final java.lang.management.OperatingSystemMXBean os = java.lang.management.ManagementFactory
			.getOperatingSystemMXBean();
		return os instanceof com.sun.management.OperatingSystemMXBean ? ((com.sun.management.OperatingSystemMXBean) os)
			.getProcessCpuTime() : 0;
	}
}
