package org.overlaplens.plot;

import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.List;

import org.overlaplens.analysis.BandRegression;
import org.overlaplens.analysis.PairDifferences;
import org.overlaplens.analysis.PatchStatistics;
import org.overlaplens.match.FeatureIndex;
import org.overlaplens.match.Overlap;
import org.overlaplens.match.OverlapFinder;
import org.overlaplens.match.PairMatches;
import org.overlaplens.match.SyntheticMontage;
import org.overlaplens.match.WindowMatcher;
import org.overlaplens.sift.Feature;
import org.overlaplens.util.AtomicFiles;

/**
 * Writes sample figures of a synthetic 2x2 block (report geometry at 2048 px, known division model) into
 * a folder, to look at them: patch_stats.png (Figure 1), quiver.png, residual_vs_radius.png, and the two
 * CSVs. Not a test; run with the test classpath: FigureSamples OUTDIR.
 */
public final class FigureSamples {

	public static void main(final String[] args) {
		final Path out = Paths.get(args.length > 0 ? args[0] : "target/figure-samples");
		final SyntheticMontage m = SyntheticMontage.report(2048, 0.01, 7);
		final List<FeatureIndex> idx = new ArrayList<>();
		for (final List<Feature> f : m.features) idx.add(new FeatureIndex(f));
		final List<PairMatches> pairs = new WindowMatcher().window(59).matchPairs(OverlapFinder.pairs(m.tiles), m.tiles,
			idx);
		final Overlap region = OverlapFinder.shared(m.tiles, 0, 1, 2, 3);
		final List<PairDifferences> d = PairDifferences.inRegion(region, m.tiles, m.features, pairs);
		final double w = region.rect(0).width(), h = region.rect(0).height();
		final List<PatchStatistics.Patch> patches = PatchStatistics.compute(d, w, h, 4);
		AtomicFiles.write(out.resolve("patch_stats.csv"), org.overlaplens.io.AnalysisCsv.patchStatistics(patches));
		AtomicFiles.write(out.resolve("band_regression.csv"), org.overlaplens.io.AnalysisCsv.bandRegression(BandRegression.compute(d, w, h, 4)));
		AtomicFiles.writeBytes(out.resolve("patch_stats.png"), Png.encode(PatchStatsFigure.render(patches, String.format(
			java.util.Locale.ROOT, "4-way region %.0f x %.0f px in 16 patches; w = 59 px, t = 200", w, h))));
		// the model's displacement over tile 0, and residual vs radius of the matches of T0,T1
		final int n = m.features.get(0).size();
		final double[] x = new double[n], y = new double[n], u = new double[n], v = new double[n];
		final double[] dd = new double[2];
		for (int i = 0; i < n; i++) {
			final Feature f = m.features.get(0).get(i);
			x[i] = f.x;
			y[i] = f.y;
			m.model.apply(f.x, f.y, dd);
			u[i] = f.x - dd[0];
			v[i] = f.y - dd[1];
		}
		AtomicFiles.writeBytes(out.resolve("quiver.png"), Png.encode(new QuiverPlot("distortion of tile T0 (raw - " +
			"corrected)", 2048, 2048, x, y, u, v).render(720, 720)));
		final PairDifferences t01 = d.get(0);
		final PairMatches p01 = pairs.get(0);
		final double[] r = new double[p01.size()], res = new double[p01.size()], flat = new double[p01.size()];
		final double[] wa = new double[2], wb = new double[2];
		for (int k = 0; k < p01.size(); k++) {
			final Feature a = m.features.get(0).get(p01.matches.get(k).indexA), b = m.features.get(1).get(p01.matches.get(
				k).indexB);
			m.tiles.get(0).toWorld(a.x, a.y, wa);
			m.tiles.get(1).toWorld(b.x, b.y, wb);
			r[k] = Math.hypot(a.x - m.model.xc(), a.y - m.model.yc());
			res[k] = Math.hypot(wa[0] - wb[0], wa[1] - wb[1]);
			flat[k] = 0.2 + 0.05 * Math.sin(k);
		}
		AtomicFiles.writeBytes(out.resolve("residual_vs_radius.png"), Png.encode(ScatterPlot.residualVsRadius(
			"T0,T1 matches: residual vs radius").add("before", r, res).add("after (fake)", r, flat).render(720, 480)));
		System.out.println("wrote " + out.toAbsolutePath() + " (" + t01.size() + " T0T1 matches in the 4-way region)");
	}
}
