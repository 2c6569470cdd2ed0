package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.fit.FitOptions;
import org.overlaplens.fit.LensEstimator;
import org.overlaplens.fit.LensFit;
import org.overlaplens.fit.SyntheticMatches;
import org.overlaplens.match.PointMatch;
import org.overlaplens.model.RadialDivisionModel;
import org.overlaplens.util.Json;

/**
 * The lens over a dataset: layers of one camera are consistent; a layer matched through another lens (the
 * camera refocused: K twice as large, the centre 60 px away) is flagged, and only it, although it pulls the pooled
 * fit.
 */
class LensByLayerTest {

	@TempDir
	Path dir;

	private static final int W = 1024;
	private static final RadialDivisionModel LENS = RadialDivisionModel.division(W, W, 3e-9, 530, 495),
		OTHER = RadialDivisionModel.division(W, W, 6e-9, 580, 460);

	/** --prior for every fit (null: none). */
	private org.overlaplens.model.LensPrior prior;

	/** Layers z = 0..4; the layer at {@code changed} (or none: -1) through the other lens. */
	private LensByLayer run(final int changed, final Path out) throws Exception {
		return run(changed, out, 5);
	}

	private LensByLayer run(final int changed, final Path out, final int layers) throws Exception {
		final SyntheticMatches s = SyntheticMatches.report(W);
		final FitOptions fo = FitOptions.reportMethod();
		fo.folds = 0;
		fo.prior = prior;
		final EstimateOptions o = new EstimateOptions();
		o.project = dir.resolve("project.xml");
		o.fit = fo;
		final List<PointMatch> pooled = new ArrayList<>();
		final Map<String, int[]> sizes = new LinkedHashMap<>();
		final Map<String, double[]> initial = new LinkedHashMap<>();
		final List<String> fixed = new ArrayList<>();
		final List<Double> z = new ArrayList<>();
		final List<LensFit> fits = new ArrayList<>();
		for (int l = 0; l < layers; l++) {
			final List<PointMatch> m = s.matches(l == changed ? OTHER : LENS, 1500, 0.3, 0.02, 20 + l);
			final Map<String, double[]> start = s.perturbedOffsets(3, 40 + l);
			final LensFit f = LensEstimator.estimate(m, s.sizes, start, "T0", fo);
			z.add((double) l);
			fits.add(f);
			final String p = l + "/";
			for (final PointMatch q : m) pooled.add(new PointMatch(p + q.tileA, q.xa, q.ya, p + q.tileB, q.xb, q.yb));
			for (final String id : s.ids) {
				sizes.put(p + id, new int[] { W, W });
				initial.put(p + id, f.offsets.get(id));
			}
			fixed.add(p + "T0");
		}
		Files.createDirectories(out);
		return PooledFit.run(pooled, sizes, initial, fixed.get(0), fixed.subList(1, fixed.size()), o, out,
			new LinkedHashMap<>(), z, fits);
	}

	@Test
	@SuppressWarnings("unchecked")
	void flagsTheLayerSeenThroughAnotherLensAndOnlyIt() throws Exception {
		final Path out = dir.resolve("changed");
		final LensByLayer b = run(3, out);
		assertEquals(Collections.singletonList(3.0), b.differing(), b.rows.toString());
		for (final LensByLayer.Row r : b.rows) {
			assertEquals(r.z == 3 ? LensByLayer.DIFFERS : LensByLayer.CONSISTENT, r.verdict, "z " + r.z + " chi2 " + r.chi2);
			assertEquals(3, r.dof, "K and the centre compared");
		}
		// the changed layer's corner shift is larger by about the lenses' difference, beyond its error
		final LensByLayer.Row odd = b.rows.get(3), even = b.rows.get(0);
		assertTrue(odd.cornerPx - even.cornerPx > 5 * Math.hypot(odd.cornerSe, even.cornerSe), odd.cornerPx + " vs " +
			even.cornerPx);
		final List<String> lines = Files.readAllLines(out.resolve(PooledFit.LENS_BY_LAYER_CSV), StandardCharsets.UTF_8);
		assertEquals("z,model,matches,inliers,K,K_se,xc,xc_se,yc,yc_se,corner_px,corner_px_se,chi2,dof,p_value,verdict",
			lines.get(0));
		assertEquals(7, lines.size(), "header, 5 layers, the pooled row");
		assertTrue(lines.get(4).startsWith("3,division,") && lines.get(4).endsWith(",differs"), lines.get(4));
		assertTrue(lines.get(6).startsWith("pooled,division,"), lines.get(6));
		assertEquals(b.rows.size() + 2, lines.size());
		assertTrue(Files.size(out.resolve(PooledFit.LENS_BY_LAYER_PNG)) > 1000, "the figure");
		final Map<String, Object> r = (Map<String, Object>) Json.parse(new String(Files.readAllBytes(out.resolve(
			"result.json")), StandardCharsets.UTF_8));
		assertEquals(Arrays.asList(3.0), r.get("layers_differing"));
	}

	/** Of two layers that differ neither can be the reference: both are flagged (apply --per-layer: each its own). */
	@Test
	void twoLayersThatDifferAreBothFlagged() throws Exception {
		final LensByLayer b = run(1, dir.resolve("two"), 2);
		assertEquals(Arrays.asList(0.0, 1.0), b.differing(), b.rows.toString());
		assertEquals(b.rows.get(0).chi2, b.rows.get(1).chi2, 1e-9 * b.rows.get(0).chi2, "the same test both ways");
	}

	@Test
	void layersOfOneLensAreConsistent() throws Exception {
		final LensByLayer b = run(-1, dir.resolve("same"));
		assertEquals(Collections.emptyList(), b.differing(), b.rows.toString());
		for (final LensByLayer.Row r : b.rows) assertTrue(r.p > LensByLayer.P_DIFFERS, "z " + r.z + " p " + r.p);
	}

	/** --prior (issue 30): each layer's deviation from the prior, its verdict, and the first layer that drifted. */
	@Test
	void withAPriorTheFirstLayerThatDriftedIsFlagged() throws Exception {
		prior = new org.overlaplens.model.LensPrior("lens.txt", "trakem2", LENS, W, W, 5);
		final Path out = dir.resolve("prior");
		final LensByLayer b = run(1, out, 2);
		assertEquals(Double.valueOf(1), b.firstDrift(), b.rows.toString());
		final List<String> lines = Files.readAllLines(out.resolve(PooledFit.LENS_BY_LAYER_CSV), StandardCharsets.UTF_8);
		assertTrue(lines.get(0).endsWith(",verdict,deviation_max_px,deviation_uncertainty_max_px,prior_verdict,first_drift"),
			lines.get(0));
		assertTrue(lines.get(1).contains(",prior_holds,"), lines.get(1));
		assertTrue(lines.get(2).endsWith(",yes") && !lines.get(2).contains("prior_holds"), lines.get(2));
		for (final int i : new int[] { 1, 3 }) assertTrue(!lines.get(i).endsWith(",yes"), lines.get(i));
	}
}
