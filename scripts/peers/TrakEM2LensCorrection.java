// TrakEM2's own lens correction, headless, for scripts/bench-peers.sh (run by Java's source launcher in a child
// JVM whose class path holds ../shared/trakem2/jars and the Maven Central artifacts that its README lists; it is
// no part of the plugin's build). Opens a TrakEM2 project, runs lenscorrection.DistortionCorrectionTask.run (the
// code behind "Lens correction" on a selection, without its dialogs) on every patch of the first layer with
// TrakEM2's defaults (those its dialogs show), the tiles "roughly in place", the first patch fixed, and prints
// the NonLinearTransform it appended to the patches, its mapping at a few points (so the caller can check its
// reading of the data string) and the wall and CPU seconds the task took (SIFT, matching, fit, applying with mipmaps).
//   java -cp CP TrakEM2LensCorrection.java PROJECT.xml [THREADS=1] [MAX_OCTAVE_SIZE (default: TrakEM2's own)]
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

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
		final int threads = args.length > 1 ? Integer.parseInt(args[1]) : 1;
		ControlWindow.setGUIEnabled(false);
		final Project project = Project.openFSProject(xml, false);
		if (project == null) throw new IllegalStateException("TrakEM2 could not open " + xml);
		final Layer layer = project.getRootLayerSet().getLayer(0);
		final List<Patch> patches = new ArrayList<>();
		for (final Displayable d : layer.getDisplayables(Patch.class)) patches.add((Patch) d);
		final CorrectDistortionFromSelectionParam p = new CorrectDistortionFromSelectionParam();
		p.firstLayerIndex = 0;
		p.lastLayerIndex = 0;
		p.tilesAreInPlace = true;
		p.maxNumThreadsSift = threads;
		if (args.length > 2) p.sift.maxOctaveSize = Integer.parseInt(args[2]);
		System.out.printf(Locale.ROOT, "PEER params sift.maxOctaveSize=%d fdSize=%d steps=%d rod=%.2f maxEpsilon=%.1f " +
			"minInlierRatio=%.2f minNumInliers=%d expected=%d desired=%d dimension=%d lambda=%g tiles=%d%n",
			p.sift.maxOctaveSize, p.sift.fdSize, p.sift.steps, p.rod, p.maxEpsilon, p.minInlierRatio, p.minNumInliers,
			p.expectedModelIndex, p.desiredModelIndex, p.dimension, p.lambda, patches.size());
		final long t0 = System.nanoTime(), cpu0 = cpuNanos();
		DistortionCorrectionTask.run(p, patches, patches.get(0), layer);
		final double seconds = (System.nanoTime() - t0) * 1e-9, cpu = (cpuNanos() - cpu0) * 1e-9;
		final CoordinateTransform ct = patches.get(0).getCoordinateTransform();
		if (ct == null) {
			System.out.println("PEER failure no lens model found");
			System.exit(3);
		}
		System.out.println("PEER class " + ct.getClass().getName());
		System.out.println("PEER data " + ct.toDataString());
		final int w = patches.get(0).getOWidth(), h = patches.get(0).getOHeight();
		for (int j = 0; j < 3; j++)
			for (int i = 0; i < 3; i++) {
				final double[] q = { i * (w - 1) / 2.0, j * (h - 1) / 2.0 };
				final double[] m = ct.apply(q.clone());
				System.out.printf(Locale.ROOT, "PEER point %.17g %.17g %.17g %.17g%n", q[0], q[1], m[0], m[1]);
			}
		System.out.printf(Locale.ROOT, "PEER seconds %.3f%n", seconds);
		System.out.printf(Locale.ROOT, "PEER cpu %.3f%n", cpu);
		System.exit(0);
	}

	/** CPU time of the whole JVM (all threads, GC included): fairer than wall time on a busy machine. */
	static long cpuNanos() {
		final java.lang.management.OperatingSystemMXBean os = java.lang.management.ManagementFactory
			.getOperatingSystemMXBean();
		return os instanceof com.sun.management.OperatingSystemMXBean ? ((com.sun.management.OperatingSystemMXBean) os)
			.getProcessCpuTime() : 0;
	}
}
