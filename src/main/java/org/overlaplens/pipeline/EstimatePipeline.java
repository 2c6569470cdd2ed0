package org.overlaplens.pipeline;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.overlaplens.OverlapLensException;
import org.overlaplens.analysis.BandRegression;
import org.overlaplens.analysis.PairDifferences;
import org.overlaplens.analysis.PatchStatistics;
import org.overlaplens.fit.FitOptions;
import org.overlaplens.fit.LensEstimator;
import org.overlaplens.fit.LensFit;
import org.overlaplens.fit.OffsetSweep;
import org.overlaplens.fit.PaperObjective;
import org.overlaplens.fit.ResultJson;
import org.overlaplens.fit.SweepObjective;
import org.overlaplens.util.AtomicFiles;
import org.overlaplens.util.Json;
import org.overlaplens.match.FeatureIndex;
import org.overlaplens.io.MatchesCsv;
import org.overlaplens.match.OffsetSolver;
import org.overlaplens.match.Overlap;
import org.overlaplens.match.OverlapFinder;
import org.overlaplens.match.PointMatch;
import org.overlaplens.match.Rect;
import org.overlaplens.match.TileGeometry;
import org.overlaplens.match.TranslationEstimate;
import org.overlaplens.sift.Feature;
import org.overlaplens.sift.SiftParameters;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2Project;
import org.overlaplens.trakem2.TrakEM2ProjectWriter;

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

	/** This run's output folder, its corrected project before it is moved into place, the mipmaps folder made. */
	private OutputFolder folder;
	private Path pending;
	private List<Path> mipmapsCreated = new ArrayList<>();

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
		TrakEM2ProjectWriter.refuseInput(o.project, o.outDir);
		final Path out = o.outDir;
		refuseOverwritingTheProject(o.project, out);
		// replaces only what an earlier run wrote and nobody changed since; refuses before writing anything
		folder = OutputFolder.open(out, "estimate", java.util.Arrays.asList(OUTPUT_NAMES));
		folder.prepare();
		try {
			final EstimateResult r = estimate(out);
			folder.record();
			return r;
		}
		catch (final RuntimeException | Error e) {
			// no result.json or corrected.xml from a failed run; say why in a clearly named file
			folder.delete("result.json");
			folder.delete("corrected.xml");
			folder.delete("render_transform.json");
			if (pending != null) deleteQuietly(pending);
			TrakEM2ProjectWriter.removeFolders(mipmapsCreated);
			try {
				folder.writeString("error.txt", "estimate failed: " +
					(e instanceof OverlapLensException ? e.getMessage() : e.toString()) + "\n");
				folder.record();
			}
			catch (final RuntimeException ignored) {
				// the folder itself is the problem; the original error says more
			}
			throw e;
		}
	}

	private EstimateResult estimate(final Path out) {
		// 1. the project, the layer, the tiles
		timer.start("read");
		final TrakEM2Project project = TileSetSource.read(o.project).project; // TrakEM2 XML or render specs
		final TileSelection sel = TileSelection.choose(project, o.layer, o.tiles, o.project);
		final List<TrakEM2Patch> patches = sel.patches;
		for (final TrakEM2Patch p : patches) folder.refuseInput(p.imagePath, "image of patch " + p.oid);
		refuseSharedImages(o.project, patches);
		o.validateAgainst(patches.get(0).oWidth, patches.get(0).oHeight);
		folder.removeEarlierOutputs();
		final int n = patches.size();
		progress.stage("read", String.format(Locale.ROOT, "%s: layer z=%s, %d tiles (%s), fixed tile %s", o.project
			.getFileName(), TileSelection.zText(sel.layer.z), n, sel.describe(), patches.get(0).oid));
		final List<TileGeometry> tiles = new ArrayList<>();
		for (final TrakEM2Patch p : patches) tiles.add(new TileGeometry(p.oid, p.oWidth, p.oHeight, p.affine()));
		final List<Overlap> overlaps = OverlapFinder.pairs(tiles, 16 * 16);
		if (overlaps.isEmpty()) throw OverlapLensException.inFile(o.project, "the chosen tiles (" + sel.describe() +
			") of layer z=" + TileSelection.zText(sel.layer.z) + " do not overlap; pick tiles that share an overlap with --tiles");
		timer.stop();
		final List<Path> inputs = new ArrayList<>();
		inputs.add(project.file);
		for (final TrakEM2Patch p : patches) inputs.add(p.imagePath);
		try (InputChecksums checksums = new InputChecksums(inputs, o.threads > 1)) {
			return estimate(out, project, sel, patches, tiles, overlaps, checksums);
		}
	}

	private EstimateResult estimate(final Path out, final TrakEM2Project project, final TileSelection sel,
		final List<TrakEM2Patch> patches, final List<TileGeometry> tiles, final List<Overlap> overlaps,
		final InputChecksums checksums)
	{
		final int n = patches.size();

		// 2. SIFT once per tile, only in its overlaps plus a margin that covers the offset tolerance
		final SiftParameters sift = o.sift.copy();
		final double margin = o.offsetTolerance + Math.max(o.window, o.analysisWindow) + 8;
		final List<List<Rect>> regions = new ArrayList<>();
		for (int i = 0; i < n; i++) regions.add(OverlapFinder.featureRegion(i, overlaps, margin));
		final boolean local = backend == null;
		final MatchingBackend b = local ? new LocalMatching(timer, progress) : backend;
		if (!local) timer.start("features");
		try (MatchingBackend.Layer layer = b.extract(patches, regions, sift, o.threads)) {
			// a distributed backend may extract lazily, when the counts are asked for
			final int[] featureCounts = layer.featureCounts();
			if (!local) timer.stop();
			// the local backend reports each tile as it is done; a distributed one has them all at once
			if (!local) for (int i = 0; i < n; i++) progress.stage("features", featureLine(patches.get(i),
				featureCounts[i]));
			return estimate(out, project, sel, patches, tiles, overlaps, layer, featureCounts, checksums);
		}
	}

	private EstimateResult estimate(final Path out, final TrakEM2Project project, final TileSelection sel,
		final List<TrakEM2Patch> patches, final List<TileGeometry> tiles, final List<Overlap> overlaps,
		final MatchingBackend.Layer layer, final int[] featureCounts, final InputChecksums checksums)
	{
		final int n = patches.size();
		// 3. the project's offsets are approximate: correct them per pair, consistently over the layer
		timer.start("offsets");
		final int[] pa = new int[overlaps.size()], pb = new int[overlaps.size()];
		for (int k = 0; k < overlaps.size(); k++) {
			pa[k] = overlaps.get(k).index(0);
			pb[k] = overlaps.get(k).index(1);
		}
		final OffsetSolver.Solution solution = OffsetSolver.consistent(n, 0, pa, pb, layer.translations(pa, pb, tiles,
			o.offsetTolerance, o.norm), MIN_SUPPORT);
		final List<TranslationEstimate> estimates = solution.estimates;
		final double[][] shift = solution.shift;
		final List<String> layerWarnings = OffsetWarnings.of(solution, overlaps, patches);
		for (final String w : layerWarnings) progress.warning(w);
		final List<TileGeometry> placed = new ArrayList<>();
		for (int i = 0; i < n; i++) {
			if (shift[i] == null) throw OverlapLensException.inFile(o.project, "tile " + patches.get(i).oid + " (" +
				patches.get(i).title + "): no overlap with reliable matches connects it to the fixed tile " + patches
					.get(0).oid + " (" + supportOf(i, pa, pb, estimates) + "); check its offset (more than " +
				fmt(o.offsetTolerance) + " px off? raise --offset-tolerance) or the images");
			placed.add(tiles.get(i).shifted(shift[i][0], shift[i][1]));
			if (i > 0) progress.stage("offsets", String.format(Locale.ROOT, "tile %s: offset corrected by (%+.2f, %+.2f)" +
				" px", patches.get(i).oid, shift[i][0], shift[i][1]));
		}
		timer.stop();

		// 4. the report's filter: closest descriptor below t within w px of the predicted position
		timer.start("matching");
		final List<List<PointMatch>> pairs = layer.matches(pa, pb, placed, o.window, o.norm);
		final List<PointMatch> matches = new ArrayList<>();
		for (int k = 0; k < pairs.size(); k++) {
			matches.addAll(pairs.get(k));
			progress.stage("matching", String.format(Locale.ROOT, "%s (%s): %d matches within %s px", overlaps.get(k)
				.label(), overlaps.get(k).kind(), pairs.get(k).size(), fmt(o.window)));
		}
		timer.stop();

		// 5. the report's analyses on the 4-way overlap of the first four tiles, with w = 59: only their
		// features are needed here
		timer.start("analyses");
		final List<List<Feature>> features = layer.features(n < 4 ? new int[0] : new int[] { 0, 1, 2, 3 });
		final List<FeatureIndex> indices = new ArrayList<>();
		for (final List<Feature> f : features) indices.add(f == null ? null : new FeatureIndex(f));
		final Analyses analyses = Analyses.run(placed, features, indices, overlaps, o, progress);
		timer.stop();

		// 6. the fit
		timer.start("fit");
		final FitOptions fo = o.fitOptions();
		final Map<String, int[]> sizes = new LinkedHashMap<>();
		final Map<String, double[]> initial = new LinkedHashMap<>();
		// Offsets in the fixed tile's pixel axes, anchored at its world origin: world offsets for unrotated
		// tiles, and still right when the whole layer is rotated or scaled (the fit places tiles by offsets).
		final TileGeometry fixedTile = placed.get(0);
		final double[] local = new double[2];
		for (final TileGeometry t : placed) {
			sizes.put(t.id, new int[] { (int) t.width, (int) t.height });
			fixedTile.toLocal(t.offsetX(), t.offsetY(), local);
			initial.put(t.id, new double[] { fixedTile.offsetX() + local[0], fixedTile.offsetY() + local[1] });
		}
		final List<String> extraWarnings = linearPartWarnings(placed, o.fit.tileModel.toString());
		for (final String w : extraWarnings) progress.warning(w);
		if (o.fit.folds > matches.size()) throw OverlapLensException.inFile(o.project, "--folds " + o.fit.folds + " is more " +
			"than the " + matches.size() + " matches found; use fewer folds");
		final LensFit fit;
		try {
			fit = LensEstimator.estimate(matches, sizes, initial, placed.get(0).id, fo);
		}
		catch (final OverlapLensException e) {
			// too few matches, a diverged or folding fit: a problem of this project's tiles
			if (e.getMessage().startsWith("--")) throw e;
			String hint = "";
			if (e.getMessage().contains("converge")) {
				double w = 0, h = 0;
				for (final Overlap ov : overlaps) {
					w = Math.max(w, ov.rect(0).width());
					h = Math.max(h, ov.rect(0).height());
				}
				hint = String.format(Locale.ROOT, "; the overlaps of the chosen tiles (largest %.0f x %.0f px) may be too " +
					"small to pin the model: choose tiles that share edges (a 2x2 block pins the centre best)", w, h);
			}
			throw OverlapLensException.inFile(o.project, e.getMessage() + hint);
		}
		progress.stage("fit", fit.model.type() + " " + describe(fit) + String.format(Locale.ROOT,
			"; residual rms %.3f -> %.3f px (held out %.3f)", fit.before.rms, fit.after.rms, fit.heldout == null
				? Double.NaN : fit.heldout.rms));
		for (final String w : fit.warnings) progress.warning(w);
		final List<String> dropped = OffsetWarnings.leftOut(fit.tiles, patches, overlaps, pairs);
		for (final String w : dropped) progress.warning(w);
		layerWarnings.addAll(dropped);
		timer.stop();

		// 7. the report's offset sweep of the second tile (Figures 2-5)
		Sweep sweep = null;
		if (o.sweepDx != null) {
			timer.start("sweep");
			final PaperObjective base = SweepObjective.of(matches, sizes, initial, placed.get(0).id, fo);
			final int moved = SweepObjective.tileIndex(matches, placed.get(0).id, placed.get(1).id);
			sweep = new Sweep(placed.get(1).id, o.sweepDx.values(), o.sweepDy.values());
			sweep.rows = OffsetSweep.run(base, moved, sweep.dxs, sweep.dys, o.threads);
			final OffsetSweep.Row best = OffsetSweep.best(sweep.rows);
			progress.stage("sweep", String.format(Locale.ROOT, "%d cells, regularizer %s: best D %.4f at dx=%s dy=%s " +
				"(K=%.3g, centre %.0f, %.0f)", sweep.rows.size(), o.fit.regularizer, best.d, fmt(best.dx), fmt(best.dy),
				best.k, best.xc, best.yc));
			timer.stop();
		}

		// 8. outputs: tables and figures first, the corrected project, result.json last
		timer.start("write");
		final StringWriter applyLog = new StringWriter();
		final int[] tile = sizes.get(placed.get(0).id);
		try {
			pending = AtomicFiles.temporary(out.resolve("corrected.xml"));
		}
		catch (final IOException e) {
			throw OverlapLensException.inFile(out.resolve("corrected.xml"), "cannot write: " + AtomicFiles.describe(e));
		}
		// the raw tiles were measured, so an earlier lens correction in the project is superseded, not stacked
		final ApplyPipeline.Options ao = new ApplyPipeline.Options();
		ao.replace = true;
		ao.createMipmaps = false;
		final ApplyPipeline.Summary applied = ApplyPipeline.correct(project, fit.model, fit.model.type(), tile, pending,
			false, o.fit.degree, ao, new PrintWriter(applyLog, true));
		for (final String line : applyLog.toString().split("\n"))
			if (line.startsWith("warning: ")) progress.warning(line.substring(9));
		final Map<String, Object> result = ResultJson.build(fit, NonLinearTransformJson.of(applied.fit));
		addWarnings(result, extraWarnings);
		addWarnings(result, layerWarnings);
		result.put("input", inputSummary(project, sel, patches, featureCounts, overlaps, estimates, shift, pairs,
			checksums));
		result.put("options", o.toMap());

		MatchesCsv.write(out.resolve("matches.csv"), matches);
		final EstimateFigures figures = EstimateFigures.make(fit, matches, initial, analyses, sweep, o);
		figures.writeAll(out);
		if (analyses.patches != null) {
			PatchStatistics.writeCsv(out.resolve("patch_stats.csv"), analyses.patches);
			BandRegression.writeCsv(out.resolve("band_regression.csv"), analyses.bands);
		}
		if (sweep != null) OffsetSweep.writeCsv(out.resolve("sweep.csv"), sweep.rows);
		final Map<String, List<List<String>>> tables = EstimateReport.tables(fit, analyses, sweep);
		AtomicFiles.writeString(out.resolve("report.html"), EstimateReport.html(o, project, patches, result, fit,
			analyses, sweep, figures, tables, applied));
		// the corrected project's mipmaps folder appears with it (TrakEM2 resolves it beside the XML)
		mipmapsCreated = TrakEM2ProjectWriter.createMipmapsFolder(out.resolve("corrected.xml"), applied.mipmapsFolder);
		folder.createdFolder(applied.mipmapsFolder);
		RenderTransformJson.write(out.resolve("render_transform.json"), applied.fit);
		AtomicFiles.moveIntoPlace(pending, out.resolve("corrected.xml"));
		pending = null;
		folder.delete("error.txt");
		AtomicFiles.writeString(out.resolve("result.json"), Json.write(result));
		timer.stop();
		timer.background("checksums", checksums.seconds());
		AtomicFiles.writeString(out.resolve("run.json"), Json.write(timer.toJson(o.threads)));
		progress.stage("done", "wrote " + out.resolve("result.json") + ", corrected.xml (" + applied.corrected.size() +
			" patches) and report.html");
		return new EstimateResult(out, fit, result, figures.images, tables);
	}

	/**
	 * Two chosen patches that show one image (file and slice; also through another spelling or a link)
	 * would match each other perfectly and tell nothing about the lens: named, not fitted.
	 */
	static void refuseSharedImages(final Path project, final List<TrakEM2Patch> patches) {
		final Map<String, TrakEM2Patch> seen = new LinkedHashMap<>();
		for (final TrakEM2Patch p : patches) {
			Path real;
			try {
				real = p.imagePath.toRealPath();
			}
			catch (final java.io.IOException | SecurityException e) {
				real = p.imagePath.toAbsolutePath().normalize(); // missing: reported when it is read
			}
			final TrakEM2Patch first = seen.putIfAbsent(real + "#" + p.sliceIndex, p);
			if (first != null) throw OverlapLensException.inFile(project, "patches " + first.oid + " (" + first.title +
				") and " + p.oid + " (" + p.title + ") show the same image " + p.imagePath.getFileName() + (p.sliceIndex
					> 0 ? " slice " + p.sliceIndex : "") + ": their overlap would match itself and say nothing about the " +
				"lens; remove one of them or choose tiles with --tiles");
		}
	}

	static String featureLine(final TrakEM2Patch p, final int features) {
		return String.format(Locale.ROOT, "tile %s (%s): %d features in its overlaps", p.oid, p.imagePath.getFileName(),
			features);
	}

	static String describe(final LensFit fit) {
		final String[] names = fit.model.reportNames();
		final StringBuilder sb = new StringBuilder();
		for (int i = 0; i < names.length; i++) {
			if (i > 0) sb.append(", ");
			sb.append(names[i]).append(" = ").append(String.format(Locale.ROOT, "%.4g", fit.modelValues[i]));
			if (fit.modelStandardErrors != null && i < fit.modelStandardErrors.length)
				sb.append(String.format(Locale.ROOT, " +- %.2g", fit.modelStandardErrors[i]));
		}
		return sb.toString();
	}

	/**
	 * Tiles whose patch affines differ from the fixed tile's in rotation, scale or shear (e.g. after a rigid
	 * montage in TrakEM2) cannot be placed by offsets alone: the difference would be read as lens distortion.
	 */
	static List<String> linearPartWarnings(final List<TileGeometry> tiles, final String tileModel) {
		final List<String> w = new ArrayList<>();
		final double[] a0 = tiles.get(0).affine();
		for (final TileGeometry t : tiles) {
			final double[] a = t.affine();
			double d = 0;
			for (int i = 0; i < 4; i++) d = Math.max(d, Math.abs(a[i] - a0[i]));
			// 1e-4 is 0.2 px across a 2048 px tile
			if (d > 1e-4 && tileModel.equals("translation")) w.add(String.format(Locale.ROOT, "patch %s is rotated or " +
				"scaled relative to the fixed tile %s (affines differ by up to %.2g): with --tile-model translation that " +
				"difference is read as lens distortion; use --tile-model rigid, similarity or affine, or estimate on the " +
				"project before montage alignment", t.id, tiles.get(0).id, d));
		}
		return w;
	}

	@SuppressWarnings("unchecked")
	private static void addWarnings(final Map<String, Object> result, final List<String> extra) {
		if (extra.isEmpty()) return;
		final Object w = result.get("warnings");
		final List<Object> all = w instanceof List ? new ArrayList<>((List<Object>) w) : new ArrayList<>();
		all.addAll(extra);
		result.put("warnings", all);
	}

	private static String supportOf(final int tile, final int[] pa, final int[] pb, final List<TranslationEstimate> e) {
		final List<String> s = new ArrayList<>();
		for (int k = 0; k < pa.length; k++)
			if (pa[k] == tile || pb[k] == tile) s.add("T" + pa[k] + "T" + pb[k] + ": " + e.get(k).support + " votes");
		return s.isEmpty() ? "no overlaps" : String.join(", ", s) + ", " + MIN_SUPPORT + " needed";
	}

	private Map<String, Object> inputSummary(final TrakEM2Project project, final TileSelection sel,
		final List<TrakEM2Patch> patches, final int[] featureCounts, final List<Overlap> overlaps,
		final List<TranslationEstimate> estimates, final double[][] shift, final List<List<PointMatch>> pairs,
		final InputChecksums checksums)
	{
		final Map<String, Object> in = new LinkedHashMap<>();
		in.put("project", project.file.getFileName().toString());
		in.put("project_sha256", checksums.get(project.file));
		in.put("layer_z", sel.layer.z);
		final List<Object> ts = new ArrayList<>();
		for (int i = 0; i < patches.size(); i++) {
			final TrakEM2Patch p = patches.get(i);
			final Map<String, Object> t = new LinkedHashMap<>();
			t.put("index", sel.indices[i]);
			t.put("oid", p.oid);
			t.put("title", p.title);
			t.put("image", p.imagePath.getFileName().toString());
			t.put("image_sha256", checksums.get(p.imagePath));
			t.put("features", featureCounts[i]);
			t.put("offset_correction", new double[] { shift[i][0], shift[i][1] });
			ts.add(t);
		}
		in.put("tiles", ts);
		final List<Object> ps = new ArrayList<>();
		for (int k = 0; k < overlaps.size(); k++) {
			final Map<String, Object> p = new LinkedHashMap<>();
			p.put("pair", overlaps.get(k).label());
			p.put("kind", overlaps.get(k).kind());
			p.put("translation_estimate", new double[] { estimates.get(k).dx, estimates.get(k).dy });
			p.put("translation_support", estimates.get(k).support);
			p.put("matches", pairs.get(k).size());
			ps.add(p);
		}
		in.put("pairs", ps);
		return in;
	}

	/** Files of DIR that a run replaces or deletes (a failed one too). */
	static final String[] OUTPUT_NAMES = { "corrected.xml", "result.json", "error.txt",
		"run.json", "matches.csv", "report.html", "patch_stats.csv", "band_regression.csv", "sweep.csv",
		"figure1_patch_stats.png", "residuals_before.png", "residuals_after.png", "residual_vs_radius.png",
		"correction_field.png", "sweep.png", "render_transform.json" };

	/** A project that is itself DIR/corrected.xml (or another output) would be lost: refuse before anything. */
	private static void refuseOverwritingTheProject(final Path project, final Path out) {
		for (final String name : OUTPUT_NAMES)
			if (AtomicFiles.sameFile(project, out.resolve(name))) throw OverlapLensException.inFile(project, "is " +
				name + " in the output folder " + out + ", which estimate replaces; choose another --out");
	}

	static void deleteQuietly(final Path p) {
		try {
			Files.deleteIfExists(p);
		}
		catch (final IOException ignored) {
			// nothing to clean up
		}
	}

	static String fmt(final double v) {
		return v == Math.rint(v) && Math.abs(v) < 1e15 ? Long.toString((long) v) : String.format(Locale.ROOT, "%.4g", v);
	}

	/** The offset sweep's grid and rows. */
	static final class Sweep {
		final String movedTile;
		final double[] dxs, dys;
		List<OffsetSweep.Row> rows;

		Sweep(final String movedTile, final double[] dxs, final double[] dys) {
			this.movedTile = movedTile;
			this.dxs = dxs;
			this.dys = dys;
		}
	}
}
