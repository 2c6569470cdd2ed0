package org.overlaplens.pipeline;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;

import org.overlaplens.OverlapLensException;
import org.overlaplens.fit.FitOptions;
import org.overlaplens.fit.LensFit;
import org.overlaplens.fit.OffsetSweep;
import org.overlaplens.fit.MeanDistanceObjective;
import org.overlaplens.fit.SweepObjective;
import org.overlaplens.match.FeatureIndex;
import org.overlaplens.match.OffsetSolver;
import org.overlaplens.match.Overlap;
import org.overlaplens.match.OverlapFinder;
import org.overlaplens.match.Rect;
import org.overlaplens.match.TileGeometry;
import org.overlaplens.match.TranslationEstimate;
import org.overlaplens.model.TilePlacement;
import org.overlaplens.report.ModelText;
import org.overlaplens.sift.Feature;
import org.overlaplens.sift.SiftParameters;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2Project;
import org.overlaplens.trakem2.TrakEM2ProjectWriter;
import org.overlaplens.util.NumberText;

/**
 * The whole estimate job: read the project, SIFT in the overlaps, the translation pre-estimate, the report's
 * window matching, the report's analyses (Figure 1, Table 2), the fit (joint estimator by default, the
 * report's objective and offset sweep on request), the corrected project and the report. Outputs are
 * written only once everything has been computed, result.json last, so a failed run leaves no
 * result.json or corrected.xml (only error.txt saying why).
 */
public final class EstimatePipeline {

	/** Pairs whose translation pre-estimate has less support are not trusted. */
	static final int MIN_SUPPORT = 12;

	private final EstimateOptions o;
	private final Progress progress;
	private final StageTimer timer = new StageTimer();

	private final MatchingBackend backend;
	/** What the run found on its layer (set once it has estimated; --all-layers pools it). */
	private LayerEstimate layer;

	public EstimatePipeline(final EstimateOptions options, final Progress progress) {
		this(options, progress, null);
	}

	/** With the features and matches computed by {@code backend} (null = in this process). */
	public EstimatePipeline(final EstimateOptions options, final Progress progress, final MatchingBackend backend) {
		this.o = options;
		this.progress = progress;
		this.backend = backend;
	}

	public EstimateResult run() {
		if (o.project == null || o.outDir == null) throw new OverlapLensException("estimate needs a project and --out");
		o.validate();
		if (o.allLayers) throw new IllegalArgumentException("estimate --all-layers runs through AllLayersEstimate");
		return intoFolder(o, progress, "estimate", OUTPUTS, this::estimate);
	}

	/**
	 * What estimate and estimate --all-layers do around their work, on options already validated: refuse an
	 * input among the outputs and a missing project before the folder is touched, open (and lock) the folder, run
	 * {@code work} into it (a stop request, Fiji's cancel, ends it between stages or inside the SIFT and fit loops)
	 * and swap the new outputs in only when it succeeds; a failed run leaves every earlier output as it was and says
	 * why in error.txt.
	 *
	 * @param what the command as the messages name it ("estimate", "estimate --all-layers")
	 */
	static <T> T intoFolder(final EstimateOptions o, final Progress progress, final String what,
		final List<String> outputs, final java.util.function.Function<OutputFolder, T> work)
	{
		TrakEM2ProjectWriter.refuseInput(o.project, o.outDir);
		// a mistyped project path makes no output folder (nor an error.txt in one)
		if (!java.nio.file.Files.exists(o.project)) throw OverlapLensException.inFile(o.project,
			"cannot read: no such file or folder");
		// a project that is itself DIR/corrected.xml (or another output) would be lost: refuse before anything
		OutputFolder.refuseBeingAnOutput(o.project, o.outDir, what.replace("estimate ", ""), outputs);
		// replaces only what an earlier run wrote and nobody changed since; refuses before writing anything
		// (and locks it: a second run into it is refused here); the earlier outputs change only when this run succeeds
		final OutputFolder folder = OutputFolder.open(o.outDir, "estimate", outputs);
		try {
			final T r = org.overlaplens.util.Cancellation.during(progress::cancelled, () -> work.apply(folder));
			folder.record();
			return r;
		}
		catch (final RuntimeException | Error e) {
			// the earlier outputs stay as they were; a run that got to work says why in a clearly named file
			folder.failed(what + " failed: " + (e instanceof OverlapLensException ? e.getMessage() : e.toString()));
			throw e;
		}
		finally {
			folder.close();
		}
	}


	/** Reads the project, chooses the layer's tiles, estimates on them and writes the outputs. */
	private EstimateResult estimate(final OutputFolder folder) {
		timer.start("read");
		final MontageInput input = MontageInput.read(o.project); // TrakEM2 XML or render specs
		final TrakEM2Project project = input.project;
		TileSelection sel = TileSelection.choose(project, o.layer, o.tiles, o.tileNames, o.project);
		List<TrakEM2Patch> patches = sel.patches;
		for (final TrakEM2Patch p : patches) folder.refuseInput(p.imagePath, "image of patch " + p.oid);
		sel.refuseSharedImages(o.project);
		for (final TrakEM2Patch p : patches) if (Math.min(p.oWidth, p.oHeight) < EstimateOptions.MIN_TILE_SIDE)
			throw OverlapLensException.inFile(o.project, "patch " + p.oid + " is " + p.oWidth + " x " + p.oHeight +
				" px; SIFT needs tiles of at least " + EstimateOptions.MIN_TILE_SIDE + " px a side");
		o.validateAgainst(patches.get(0).oWidth, patches.get(0).oHeight);
		folder.removeEarlierOutputs();
		progress.stage("read", String.format(Locale.ROOT, "%s: layer z=%s, %d tiles (%s), fixed tile %s", o.project
			.getFileName(), TileSelection.zText(sel.layer.z), patches.size(), sel.describe(), TileName.of(patches.get(0))));
		TileSet tiles = placed(patches);
		List<Overlap> overlaps = OverlapFinder.pairs(tiles.geometry(), 16 * 16);
		// a stray tile (no overlap with any other) is left out with a warning, unless --strict
		final List<String> strays = strays(patches, overlaps, sel);
		if (!strays.isEmpty()) {
			final java.util.Set<Integer> out = new java.util.TreeSet<>();
			for (int i = 0; i < patches.size(); i++) out.add(i);
			for (final Overlap ov : overlaps) {
				out.remove(ov.index(0));
				out.remove(ov.index(1));
			}
			sel = sel.without(out);
			patches = sel.patches;
			tiles = placed(patches);
			overlaps = OverlapFinder.pairs(tiles.geometry(), 16 * 16);
			for (final String w : strays) progress.warning(w);
		}
		// wrong o_width/o_height on every patch also leaves no overlap: the size mismatch is the cause to name
		if (overlaps.isEmpty()) for (final TrakEM2Patch p : patches) TileFeatures.checkImage(p);
		if (overlaps.isEmpty()) throw OverlapLensException.inFile(o.project, "the chosen tiles (" + sel.describe() +
			") of layer z=" + TileSelection.zText(sel.layer.z) + " do not overlap; pick tiles that share an overlap with --tiles");
		timer.stop();
		final List<Path> inputs = new ArrayList<>();
		inputs.add(project.file);
		for (final TrakEM2Patch p : patches) inputs.add(p.imagePath);
		// a distributed backend hashes the images where it reads them
		try (InputChecksums checksums = new InputChecksums(inputs, o.threads > 1 && backend == null)) {
			final LayerEstimate layer = estimateLayer(patches, tiles, overlaps);
			this.layer = layer;
			layer.layerWarnings.addAll(0, strays);
			if (layer.imageChecksums != null) for (int i = 0; i < patches.size(); i++) checksums.known(patches.get(i)
				.imagePath, layer.imageChecksums[i]);
			if (backend != null) timer.backend(backend.runInfo());
			return EstimateOutputs.write(folder, o, input, sel, layer, checksums, timer, progress);
		}
	}

	/** What the run found on its layer (its matches, its fit), once {@link #run} has returned. */
	LayerEstimate layerEstimate() {
		return layer;
	}

	private static TileSet placed(final List<TrakEM2Patch> patches) {
		final List<TileGeometry> geometry = new ArrayList<>();
		for (final TrakEM2Patch p : patches) geometry.add(new TileGeometry(p.oid, p.oWidth, p.oHeight, p.affine()));
		return TileSet.placed(geometry);
	}

	/**
	 * One warning per tile that overlaps no other (a stray tile of the montage), which estimate leaves out;
	 * none when no two tiles overlap at all (the caller refuses that) or when fewer than 2 tiles would remain.
	 * With --strict such a tile is refused instead.
	 */
	private List<String> strays(final List<TrakEM2Patch> patches, final List<Overlap> overlaps, final TileSelection sel) {
		final List<String> w = new ArrayList<>();
		if (overlaps.isEmpty()) return w;
		final boolean[] has = new boolean[patches.size()];
		for (final Overlap ov : overlaps) has[ov.index(0)] = has[ov.index(1)] = true;
		for (int i = 0; i < has.length; i++) {
			if (has[i]) continue;
			final TrakEM2Patch p = patches.get(i);
			if (o.strict) throw OverlapLensException.inFile(o.project, "tile " + p.oid + " (" + p.title + ", index " +
				sel.indices[i] + ") of layer z=" + TileSelection.zText(sel.layer.z) + " overlaps no other tile; check its " +
				"offset, or leave it out (--tiles, or without --strict)");
			w.add("tile " + p.oid + " (" + p.title + ", index " + sel.indices[i] + ") overlaps no other tile: left out " +
				"of the estimate (check its offset; --strict refuses such a tile)");
		}
		return w;
	}

	/**
	 * The per-layer work of estimate on one tile set - the patches' ids, sizes and placement in the project,
	 * the first tile fixed - and its overlaps: SIFT, the offset pre-estimate, the report's matching and
	 * analyses, the fit and the sweep.
	 */
	LayerEstimate estimateLayer(final List<TrakEM2Patch> patches, final TileSet tiles, final List<Overlap> overlaps) {
		final LayerEstimate r = new LayerEstimate(patches, overlaps);
		final int n = patches.size();

		// 1. SIFT once per tile, only in its overlaps plus a margin that covers the offset tolerance
		final SiftParameters sift = o.sift.copy();
		final double margin = o.offsetTolerance + Math.max(o.window, o.analysisWindow) + 8;
		final List<List<Rect>> regions = new ArrayList<>();
		for (int i = 0; i < n; i++) regions.add(OverlapFinder.featureRegion(i, overlaps, margin));
		final boolean local = backend == null;
		final MatchingBackend b = local ? new LocalMatching(timer, progress) : backend;
		if (!local) timer.start("features");
		try (MatchingBackend.Layer features = b.extract(patches, regions, sift, o.threads)) {
			// a distributed backend may extract lazily, when the counts are asked for
			r.featureCounts = features.featureCounts();
			r.imageChecksums = features.imageChecksums();
			if (!local) timer.stop();
			// the local backend reports each tile as it is done; a distributed one has them all at once
			if (!local) for (int i = 0; i < n; i++) progress.step("features", i + 1, n, featureLine(patches.get(i),
				r.featureCounts[i]));
			final int[] pa = new int[overlaps.size()], pb = new int[overlaps.size()];
			for (int k = 0; k < overlaps.size(); k++) {
				pa[k] = overlaps.get(k).index(0);
				pb[k] = overlaps.get(k).index(1);
			}
			correctOffsets(r, tiles, features, pa, pb);
			match(r, features, pa, pb);
			analyse(r, features);
		}
		fit(r);
		if (o.sweepDx != null) sweep(r);
		return r;
	}

	/** 2. The project's offsets are approximate: correct them per pair, consistently over the layer. */
	private void correctOffsets(final LayerEstimate r, final TileSet tiles, final MatchingBackend.Layer features,
		final int[] pa, final int[] pb)
	{
		timer.start("offsets");
		final List<TrakEM2Patch> patches = r.patches;
		final OffsetSolver.Solution solution = OffsetSolver.consistent(patches.size(), 0, pa, pb, features.translations(pa,
			pb, tiles.geometry(), o.offsetTolerance, o.norm), MIN_SUPPORT);
		r.estimates = solution.estimates;
		r.shift = solution.shift;
		final String ambiguous = OffsetWarnings.unresolved(solution, r.overlaps, patches);
		if (ambiguous != null) throw OverlapLensException.inFile(o.project, ambiguous);
		r.layerWarnings.addAll(OffsetWarnings.of(solution, r.overlaps, patches));
		for (final String w : r.layerWarnings) progress.warning(w);
		for (int i = 0; i < patches.size(); i++) {
			if (r.shift[i] == null) throw OverlapLensException.inFile(o.project, "tile " + TileName.of(patches.get(i)) +
				": " + unconnected(i, pa, pb, r.estimates, r.overlaps, TileName.all(patches)));
			if (i > 0) progress.stage("offsets", String.format(Locale.ROOT, "tile %s: offset corrected by (%+.2f, %+.2f)" +
				" px", TileName.of(patches.get(i)), r.shift[i][0], r.shift[i][1]));
		}
		r.placed = tiles.shifted(r.shift);
		timer.stop();
	}

	/** 3. The report's filter: closest descriptor below t within w px of the predicted position. */
	private void match(final LayerEstimate r, final MatchingBackend.Layer features, final int[] pa, final int[] pb) {
		timer.start("matching");
		r.pairs = features.matches(pa, pb, r.placed.geometry(), o.window, o.norm);
		for (int k = 0; k < r.pairs.size(); k++) {
			r.matches.addAll(r.pairs.get(k));
			progress.stage("matching", String.format(Locale.ROOT, "%s (%s): %d matches within %s px", TileName.pair(r
				.overlaps.get(k), r.patches), r.overlaps.get(k).kind(), r.pairs.get(k).size(), NumberText.asTyped(o.window)));
		}
		timer.stop();
	}

	/**
	 * 4. The report's analyses on one 4-way overlap (the block nearest the montage centre), with w = 59: only
	 * its four tiles' features are needed here.
	 */
	private void analyse(final LayerEstimate r, final MatchingBackend.Layer features) {
		timer.start("analyses");
		final int[] block = FourWayOverlapAnalysis.centralBlock(r.placed.geometry());
		final List<List<Feature>> f = features.features(block == null ? new int[0] : block);
		final List<FeatureIndex> indices = new ArrayList<>();
		for (final List<Feature> t : f) indices.add(t == null ? null : new FeatureIndex(t));
		final List<String> names = new ArrayList<>();
		for (final TrakEM2Patch p : r.patches) names.add(TileName.of(p));
		r.analysis = FourWayOverlapAnalysis.run(block, r.placed.geometry(), names, f, indices, r.overlaps, o, progress);
		timer.stop();
	}

	/** 5. The fit: a problem of the data is one of this project's tiles (named), an option error stays one. */
	private void fit(final LayerEstimate r) {
		timer.start("fit");
		// under --tile-model auto the placement is chosen by the fit (tileModel is its translation placeholder)
		if (!o.fit.tileModelAuto) r.placementWarnings.addAll(linearPartWarnings(r.placed.geometry(), o.fit.tileModel));
		for (final String w : r.placementWarnings) progress.warning(w);
		if (o.fit.folds > r.matches.size()) throw OverlapLensException.inFile(o.project, "--folds " + o.fit.folds +
			" is more " +
			"than the " + r.matches.size() + " matches found; use fewer folds");
		try {
			r.fit = r.placed.fit(r.matches, o.fitOptions());
		}
		catch (final OverlapLensException e) {
			throw fitError(e, o.project, r.overlaps);
		}
		final LensFit fit = r.fit;
		progress.stage("fit", fit.model.type() + " " + ModelText.describe(fit) + String.format(Locale.ROOT,
			"; residual rms %.3f -> %.3f px (held out %.3f)", fit.before.rms, fit.after.rms, fit.heldout == null
				? Double.NaN : fit.heldout.rms));
		for (final String w : fit.warnings) progress.warning(w);
		final List<String> dropped = OffsetWarnings.leftOut(fit.tiles, r.patches, r.overlaps, r.pairs);
		for (final String w : dropped) progress.warning(w);
		r.layerWarnings.addAll(dropped);
		timer.stop();
	}

	/**
	 * The fit's error as estimate reports it: too few matches, a diverged or folding fit is a problem of this
	 * project's tiles (named, with a hint on the overlaps when the fit did not converge); an option error stays
	 * as it is.
	 */
	static OverlapLensException fitError(final OverlapLensException e, final Path project,
		final List<Overlap> overlaps)
	{
		if (e.kind() == OverlapLensException.Kind.BAD_OPTION) return e;
		String hint = "";
		if (e.kind() == OverlapLensException.Kind.NOT_CONVERGED) {
			double w = 0, h = 0;
			for (final Overlap ov : overlaps) {
				w = Math.max(w, ov.rect(0).width());
				h = Math.max(h, ov.rect(0).height());
			}
			hint = String.format(Locale.ROOT, "; the overlaps of the chosen tiles (largest %.0f x %.0f px) may be too " +
				"small to pin the model: choose tiles that share edges (a 2x2 block pins the centre best)", w, h);
		}
		return OverlapLensException.inFile(e.kind(), project, e.getMessage() + hint);
	}

	/** 6. The report's offset sweep of the second tile (Figures 2-5). */
	private void sweep(final LayerEstimate r) {
		timer.start("sweep");
		final FitOptions fo = o.fitOptions();
		final MeanDistanceObjective base = r.placed.sweepObjective(r.matches, fo);
		final List<String> ids = r.placed.ids();
		final int moved = SweepObjective.tileIndex(r.matches, ids.get(0), ids.get(1));
		final double[] dxs = o.sweepDx.values(), dys = o.sweepDy.values();
		r.sweep = new LayerEstimate.Sweep(ids.get(1), dxs, dys, OffsetSweep.run(base, moved, dxs, dys, o.threads));
		final OffsetSweep.Row best = OffsetSweep.best(r.sweep.rows);
		progress.stage("sweep", String.format(Locale.ROOT, "%d cells, regularizer %s: best D %.4f at dx=%s dy=%s " +
			"(K=%.3g, centre %.0f, %.0f)", r.sweep.rows.size(), o.fit.regularizer, best.d, NumberText.asTyped(best.dx),
			NumberText.asTyped(best.dy), best.k, best.xc, best.yc));
		final String ranOff = OffsetSweep.ranOffWarning(r.sweep.rows, r.fit.model.width, r.fit.model.height);
		if (ranOff != null) {
			progress.warning(ranOff);
			r.layerWarnings.add(ranOff);
		}
		timer.stop();
	}

	static String featureLine(final TrakEM2Patch p, final int features) {
		return String.format(Locale.ROOT, "tile %s: %d features in its overlaps", TileName.of(p), features);
	}

	/**
	 * Tiles whose patch affines differ from the fixed tile's in rotation, scale or shear (e.g. after a rigid
	 * montage in TrakEM2) cannot be placed by offsets alone: the difference would be read as lens distortion.
	 */
	static List<String> linearPartWarnings(final List<TileGeometry> tiles, final TilePlacement tileModel) {
		final List<String> w = new ArrayList<>();
		final double[] a0 = tiles.get(0).affine();
		for (final TileGeometry t : tiles) {
			final double[] a = t.affine();
			double d = 0;
			for (int i = 0; i < 4; i++) d = Math.max(d, Math.abs(a[i] - a0[i]));
			// 1e-4 is 0.2 px across a 2048 px tile
			if (d > 1e-4 && tileModel == TilePlacement.TRANSLATION) w.add(String.format(Locale.ROOT, "patch %s is rotated or " +
				"scaled relative to the fixed tile %s (affines differ by up to %.2g): with --tile-model translation that " +
				"difference is read as lens distortion; use --tile-model rigid, similarity or affine, or estimate on the " +
				"project before montage alignment", t.id, tiles.get(0).id, d));
		}
		return w;
	}

	/**
	 * Overlaps narrower than this (px, their short side) hold too few SIFT features to place a tile: the
	 * descriptor window (16 x 16 samples at the feature's scale) and the first octaves' borders eat most of them.
	 * Measured on synth's 2048 px tiles with exact offsets (2x2): 2% (41 px) and more placed every tile, 1% (20 px)
	 * none (0 votes).
	 */
	static final double MIN_OVERLAP_PX = 32;

	/**
	 * Why no chain of reliable pairs reaches tile {@code tile}: overlaps too narrow for SIFT (no option helps), or
	 * each pair's votes, with what a reliable one needs (at least MIN_SUPPORT agreeing and a fifth of all votes).
	 */
	static String unconnected(final int tile, final int[] pa, final int[] pb, final List<TranslationEstimate> e,
		final List<Overlap> overlaps, final List<String> names)
	{
		final List<String> s = new ArrayList<>();
		double widest = 0;
		for (int k = 0; k < pa.length; k++) {
			if (pa[k] != tile && pb[k] != tile) continue;
			final TranslationEstimate ek = e.get(k);
			s.add("with " + names.get(pa[k] == tile ? pb[k] : pa[k]) + ": " + ek.support + " of " + ek.votes + " votes agree");
			final Rect rect = overlaps.get(k).rect(0);
			widest = Math.max(widest, Math.min(rect.width(), rect.height()));
		}
		if (s.isEmpty()) return "it overlaps no other tile; check its offset or leave it out (--tiles)";
		if (widest < MIN_OVERLAP_PX) return String.format(Locale.ROOT, "its overlaps are at most %.0f px wide, too " +
			"narrow for SIFT to find features to match (about %.0f px or more needed; %s); no option helps: acquire " +
			"the montage with more overlap (10%% of the tile is usual)", widest, MIN_OVERLAP_PX, String.join(", ", s));
		return "no overlap with reliable matches connects it to the fixed tile " + names.get(0) + " (" + String.join(", ", s) +
			"; a pair is reliable with at least " + MIN_SUPPORT + " agreeing and a fifth of all its votes); check its " +
			"offset (more than the --offset-tolerance off?) or the images";
	}

	/** Files of DIR that a run replaces or deletes (a failed one too). */
	static final List<String> OUTPUTS = Arrays.asList(EstimateOutputs.NAMES);
}
