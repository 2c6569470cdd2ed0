package org.overlaplens.pipeline;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.overlaplens.io.RenderTransformJson;
import org.overlaplens.OverlapLensException;
import org.overlaplens.fit.FitOptions;
import org.overlaplens.util.AtomicFiles;
import org.overlaplens.util.Json;
import org.overlaplens.model.AffineFreeCorrection;
import org.overlaplens.model.LensModel;
import org.overlaplens.model.ModelJson;
import org.overlaplens.model.PointMap;
import org.overlaplens.trakem2.CoordinateTransformSpec;
import org.overlaplens.trakem2.CoordinateTransforms;
import org.overlaplens.trakem2.NonLinearTransform;
import org.overlaplens.trakem2.NonLinearTransformFit;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2Project;
import org.overlaplens.trakem2.TrakEM2ProjectReader;
import org.overlaplens.trakem2.TrakEM2ProjectWriter;

/**
 * {@code apply}: writes the lens correction of a result.json into a TrakEM2 project. The model (e.g.
 * the division model, eq. 1-2 of the report) is fitted by a degree-d NonLinearTransform over the
 * model's tile size, which is added to every patch of that source size.
 */
public final class ApplyPipeline {

	private ApplyPipeline() {}

	/** The stage of apply's progress lines. */
	static final String STAGE = "apply";

	/**
	 * apply's options ({@link ApplyOptionSpecs#SET} declares each once): what to correct with what, and how apply
	 * treats an existing output and a patch that already has a lens correction.
	 */
	public static final class Options {
		/** The TrakEM2 project to correct (never modified). */
		public Path project;
		/** result.json of estimate or fit (its "model"). */
		public Path model;
		/** The corrected project (a new file unless {@link #force}). */
		public Path out;
		/** Also correct patches whose o_width x o_height differs from the model's tile size. */
		public boolean forceSize;
		/** Degree of the NonLinearTransform fitted to the model. */
		public int degree = new FitOptions().degree;
		/** Replace an existing output file (never an input). */
		public boolean force;
		/** Swap an existing lens correction for the new one ({@code --replace}) or add after it ({@code --append}). */
		public boolean replace, append;
		/**
		 * {@code --per-layer}: the model file is estimate --all-layers' pooled result.json; the layers it names in
		 * "layers_differing" get their own model from DIR/layer-Z/result.json ({@link PerLayerModels}).
		 */
		public boolean perLayer;
		/**
		 * {@code --keep-positions}: the patches keep their places (for those who re-run the montage anyway) instead of
		 * moving to result.json's "corrected_placements", the fitted placements made consistent with the correction.
		 */
		public boolean keepPositions;
		/**
		 * {@code --allow-differing-layers}: put a pooled model on the layers its "layers_differing" names (refused
		 * otherwise, {@link PerLayerModels#refuseDiffering}).
		 */
		public boolean allowDifferingLayers;
		/** Create the corrected project's mipmaps folder beside it (estimate does this itself, at the end). */
		boolean createMipmaps = true;

		/** Refuses options out of their bounds, or that exclude each other, in one line naming the option. */
		public void validate() {
			ApplyOptionSpecs.SET.checkRequired(this);
			ApplyOptionSpecs.SET.check(this);
			if (replace && append) throw OverlapLensException.badOption("--replace and --append exclude each other");
		}
	}

	/** What apply did. */
	public static final class Summary {
		public final NonLinearTransformFit.Result fit;
		/** Oids of the corrected patches, and those left as they were (source size differs). */
		public final List<String> corrected, skipped;
		/** The corrected project's mipmaps_folder, relative to its folder. */
		public final String mipmapsFolder;
		/** Oids of the corrected patches moved to their fitted placements (the others kept theirs). */
		public final List<String> placed;

		Summary(final NonLinearTransformFit.Result fit, final List<String> corrected, final List<String> skipped,
			final String mipmapsFolder, final List<String> placed)
		{
			this.fit = fit;
			this.corrected = corrected;
			this.skipped = skipped;
			this.mipmapsFolder = mipmapsFolder;
			this.placed = placed;
		}
	}

	/**
	 * Writes {@code options.out}, the project corrected by the model of {@code options.model}, and its render
	 * transform spec beside it.
	 *
	 * @param progress what was done (stage "apply") and warnings, one line each
	 */
	public static Summary run(final Options options, final Progress progress) {
		options.validate();
		final Path project = options.project, resultJson = options.model, out = options.out;
		final boolean forceSize = options.forceSize;
		final int degree = options.degree;
		// the output is never an input, whatever --force says; nor an existing file without it
		TrakEM2ProjectWriter.refuseInput(project, out);
		AtomicFiles.refuseInput(resultJson, out, "--model file");
		final Map<String, Object> root = readRoot(resultJson);
		@SuppressWarnings("unchecked")
		final Map<String, Object> model = (Map<String, Object>) root.get("model");
		final PointMap fitted = ModelJson.fromJson(model, resultJson);
		final int[] tile = ModelJson.tileSize(model, resultJson);
		// one fold check for every family (division as the radial family with one term)
		final String fold = ModelJson.lensModel(model, resultJson).foldProblem();
		if (fold != null) throw OverlapLensException.inFile(resultJson, fold + "; it cannot be written as a correction");
		// the correction as estimate writes it: its affine part goes into the placements
		final PointMap map = AffineFreeCorrection.of(fitted, tile[0], tile[1]);
		warnUnlessApply(root, resultJson, progress);
		// render's form of the same correction beside the corrected project: the same guards as the project
		final Path renderSpec = renderSpecBeside(out);
		TrakEM2ProjectWriter.refuseInput(project, renderSpec);
		AtomicFiles.refuseInput(resultJson, renderSpec, "--model file");
		final TrakEM2Project p = TrakEM2ProjectReader.read(project);
		if (!options.perLayer && !options.allowDifferingLayers) PerLayerModels.refuseDiffering(root, resultJson, p,
			"apply", true);
		for (final TrakEM2Patch patch : p.patches()) if (patch.imagePath != null) {
			AtomicFiles.refuseInput(patch.imagePath, out, "image of patch " + patch.oid + " (" + patch.title + ")");
			AtomicFiles.refuseInput(patch.imagePath, renderSpec, "image of patch " + patch.oid + " (" + patch.title +
				")");
		}
		AtomicFiles.refuseExisting(out, options.force);
		AtomicFiles.refuseExisting(renderSpec, options.force);
		final Map<String, CoordinateTransformSpec> own = options.perLayer ? PerLayerModels.transforms(root, resultJson,
			p, tile, degree, progress) : new LinkedHashMap<>();
		final Map<String, double[]> placements = options.keepPositions || options.perLayer ? new LinkedHashMap<>() :
			placements(root, resultJson, p);
		final String kept = options.keepPositions ? "positions kept (--keep-positions)" : options.perLayer ?
			"positions kept (--per-layer: a pooled result has no placements); re-run the montage alignment" : placements
				.isEmpty() ? "positions kept (" + resultJson.getFileName() + " has no corrected_placements for these " +
					"patches); re-run the montage alignment" : null;
		final Summary s = correct(p, map, String.valueOf(model.get("type")), tile, out, forceSize, degree, options,
			own, placements, kept, c -> writeWithMipmaps(c, out, options), progress);
		AtomicFiles.write(renderSpec, RenderTransformJson.encode(s.fit));
		progress.stage(STAGE, "render transform spec -> " + renderSpec);
		return s;
	}

	/**
	 * The work of apply for a model already in memory (estimate calls this): fits the NonLinearTransform
	 * over the tile and writes it into every patch of that source size.
	 *
	 * @param modelName for the progress line only, e.g. "division"
	 */
	public static Summary correct(final TrakEM2Project p, final PointMap map, final String modelName,
		final int[] tile, final Path out, final boolean forceSize, final int degree, final Options options,
		final Progress progress)
	{
		return correct(p, map, modelName, tile, out, forceSize, degree, options, new LinkedHashMap<>(),
			new LinkedHashMap<>(), null, c -> writeWithMipmaps(c, out, options), progress);
	}

	/**
	 * @param own patches (oid) that get another transform than map's (apply --per-layer)
	 * @param placements patch oid -> its affine after the correction ({@link CorrectedPlacements}); a corrected
	 *          patch named there moves to it, unless it keeps a transform other than its lens correction
	 * @param kept why there are no placements, for the progress line (null: none said)
	 * @param out where the corrected project goes (its folder for relative image paths)
	 * @param write writes the corrected project: apply's file beside its mipmaps folder, estimate's output folder
	 */
	static Summary correct(final TrakEM2Project p, final PointMap map, final String modelName, final int[] tile,
		final Path out, final boolean forceSize, final int degree, final Options options,
		final Map<String, CoordinateTransformSpec> own, final Map<String, double[]> placements, final String kept,
		final java.util.function.Consumer<TrakEM2ProjectWriter.Corrected> write, final Progress progress)
	{
		final PointMap lens = map instanceof AffineFreeCorrection ? ((AffineFreeCorrection) map).original() : map;
		if (lens instanceof LensModel) {
			final String fold = ((LensModel) lens).foldProblem();
			if (fold != null) throw OverlapLensException.inFile(p.file, "refusing to write the model: " + fold);
		}
		TrakEM2ProjectWriter.refuseInput(p.file, out);
		final Path project = p.file;
		final List<String> corrected = new ArrayList<>(), skipped = new ArrayList<>();
		final List<TrakEM2Patch> forced = new ArrayList<>();
		for (final TrakEM2Patch patch : p.patches()) {
			final boolean fits = patch.oWidth == tile[0] && patch.oHeight == tile[1];
			if (fits || forceSize) corrected.add(patch.oid);
			else skipped.add(patch.oid);
			if (!fits && forceSize) forced.add(patch);
		}
		// a transform OverlapLens cannot evaluate stays as it is (verbatim), and so does its patch: the
		// corrected box cannot be computed through it
		final List<String> unknown = new ArrayList<>();
		for (final java.util.Iterator<String> it = corrected.iterator(); it.hasNext();) {
			final TrakEM2Patch patch = p.patch(it.next());
			for (final CoordinateTransformSpec existing : patch.transforms) {
				try {
					CoordinateTransforms.toPointMap(existing);
				}
				catch (final IllegalArgumentException e) {
					progress.warning(String.format(Locale.ROOT, "patch %s (%s) keeps its coordinate transform and " +
						"is not corrected: %s", patch.oid, patch.title, e.getMessage()));
					unknown.add(patch.oid);
					it.remove();
					break;
				}
			}
		}
		skipped.addAll(unknown);
		if (corrected.isEmpty() && !unknown.isEmpty())
			throw OverlapLensException.inFile(project, "no patch can be corrected: the coordinate transforms of " +
				"patches " + String.join(", ", unknown) + " cannot be evaluated by OverlapLens");
		if (corrected.isEmpty())
			throw OverlapLensException.inFile(project, "no patch has the model's tile size " + tile[0] + " x " +
				tile[1] + " px" + (p.patches().isEmpty() ? " (the project has no patches)" : "; use --force-size to correct them anyway"));

		// a patch that already holds a lens correction would get a second one on top
		if (!options.replace && !options.append) for (final String oid : corrected) {
			final TrakEM2Patch patch = p.patch(oid);
			for (final CoordinateTransformSpec existing : patch.transforms) if (existing.containsLensCorrection())
				throw OverlapLensException.atLine(project, patch.line, "patch " + oid + " (" + patch.title + ") already " +
					"has a lens correction (" + NonLinearTransform.CLASS_NAME + "); pass --replace to swap it for this " +
					"model, or --append to add this one after it");
		}

		final NonLinearTransformFit.Result fit = NonLinearTransformFit.fit(map, tile[0], tile[1], degree);
		progress.stage(STAGE, String.format(Locale.ROOT, "fitted %s of degree %d to the %s model over the model's " +
			"%d x %d px tile: max error %.3g px, rms %.3g px", NonLinearTransform.CLASS_NAME, degree, modelName, tile[0],
			tile[1], fit.maxErrorPx, fit.rmsErrorPx));
		if (fit.maxErrorPx > 0.1)
			progress.warning(String.format(Locale.ROOT, "the fit is off by up to %.3g px; try a higher --degree",
				fit.maxErrorPx));
		// --force-size: the transform is used over other patch sizes, where the polynomial extrapolates; its
		// error there is what those patches get
		final Map<String, double[]> forcedError = new LinkedHashMap<>();
		for (final TrakEM2Patch s : forced) forcedError.computeIfAbsent(s.oWidth + " x " + s.oHeight, k ->
			NonLinearTransformFit.error(fit.transform, map, s.oWidth, s.oHeight));
		for (final Map.Entry<String, double[]> e : forcedError.entrySet()) {
			progress.stage(STAGE, String.format(Locale.ROOT, "over the %s px patches corrected with --force-size: max " +
				"error %.3g px, rms %.3g px", e.getKey(), e.getValue()[0], e.getValue()[1]));
			if (!(e.getValue()[0] <= 0.1)) progress.warning(String.format(Locale.ROOT, "on the %s px patches the " +
				"fit is off by up to %.3g px (the model is fitted over %d x %d px only)", e.getKey(), e.getValue()[0],
				tile[0], tile[1]));
		}
		for (final String oid : skipped) {
			if (unknown.contains(oid)) continue;
			final TrakEM2Patch s = p.patch(oid);
			progress.warning(String.format(Locale.ROOT, "patch %s (%s) is %d x %d px, not the model's %d x %d; " +
				"left as it is (--force-size corrects it anyway)", s.oid, s.title, s.oWidth, s.oHeight, tile[0], tile[1]));
		}
		for (final TrakEM2Patch s : forced)
			progress.warning(String.format(Locale.ROOT, "patch %s (%s) is %d x %d px, not the model's %d x %d; " +
				"corrected anyway (--force-size)", s.oid, s.title, s.oWidth, s.oHeight, tile[0], tile[1]));

		final CoordinateTransformSpec ct = CoordinateTransformSpec.ict(NonLinearTransform.CLASS_NAME, fit.transform.format());
		final Map<String, CoordinateTransformSpec> cts = new LinkedHashMap<>();
		for (final String oid : corrected) cts.put(oid, own.getOrDefault(oid, ct));
		// a placement holds for the raw pixels the fit saw: not for a patch that keeps another transform before it
		final Map<String, double[]> moves = new LinkedHashMap<>();
		final List<String> stay = new ArrayList<>();
		for (final String oid : corrected) {
			final double[] at = placements.get(oid);
			if (at == null) continue;
			boolean lensOnly = true;
			for (final CoordinateTransformSpec existing : p.patch(oid).transforms)
				lensOnly &= options.replace && existing.isLensCorrectionOnly();
			if (lensOnly) moves.put(oid, at);
			else stay.add(oid);
		}
		if (!stay.isEmpty()) progress.warning("patches " + String.join(", ", stay) + " keep their positions: they " +
			"have coordinate transforms besides a lens correction, so the fitted placements do not hold for them");
		final TrakEM2ProjectWriter.Corrected c = TrakEM2ProjectWriter.prepare(p, cts, out, options.replace, moves);
		write.accept(c);
		final String mipmaps = c.mipmapsFolder;
		progress.stage(STAGE, "corrected " + corrected.size() + " of " + p.patches().size() + " patches -> " + out +
			(moves.isEmpty() ? kept == null ? "" : "; " + kept : "; " + moves.size() + " moved to their fitted placements"));
		return new Summary(fit, corrected, skipped, mipmaps, new ArrayList<>(moves.keySet()));
	}

	/**
	 * Writes the corrected project and, with it, its (empty) mipmaps folder: the folder is made just before
	 * the XML is moved into place and removed again when that fails, so a failed run leaves neither.
	 */
	private static void writeWithMipmaps(final TrakEM2ProjectWriter.Corrected c, final Path out, final Options options) {
		// what a killed apply left beside its output (recognisable by name, its process gone)
		if (options.createMipmaps) AtomicFiles.removeStaleTemporaries(out.toAbsolutePath().normalize().getParent());
		final List<Path> created = options.createMipmaps ? AtomicFiles.createMissingFolders(TrakEM2ProjectWriter
			.mipmapsDir(out, c.mipmapsFolder), TrakEM2ProjectWriter.MIPMAPS_FOLDER) : new ArrayList<>();
		try {
			AtomicFiles.writeBytes(out, c.bytes);
		}
		catch (final RuntimeException e) {
			AtomicFiles.removeFolders(created);
			throw e;
		}
	}

	/**
	 * render's form of the correction beside CORRECTED.xml, named after it ({@code CORRECTED.render_transform.json}),
	 * so two corrected projects in one folder each keep their own.
	 */
	public static Path renderSpecBeside(final Path out) {
		final Path o = out.toAbsolutePath().normalize();
		final String name = o.getFileName().toString().replaceFirst("(?i)(\\.xml)?(\\.gz)?$", "");
		return o.resolveSibling(name + ".render_transform.json");
	}

	/**
	 * result.json's "corrected_placements" for the patches of this project (by oid); none when the file has none
	 * (an older result.json, or one of {@code fit}).
	 */
	static Map<String, double[]> placements(final Map<String, Object> root, final Path resultJson,
		final TrakEM2Project p)
	{
		final Map<String, double[]> out = new LinkedHashMap<>();
		final Object cp = root.get("corrected_placements");
		if (!(cp instanceof Map) || !(((Map<?, ?>) cp).get("tiles") instanceof Map)) return out;
		for (final Map.Entry<?, ?> e : ((Map<?, ?>) ((Map<?, ?>) cp).get("tiles")).entrySet()) {
			final String oid = String.valueOf(e.getKey());
			final double[] at = new double[6];
			final boolean ok = e.getValue() instanceof List && ((List<?>) e.getValue()).size() == 6;
			for (int i = 0; ok && i < 6; i++) {
				final Object v = ((List<?>) e.getValue()).get(i);
				if (!(v instanceof Number) || !Double.isFinite(((Number) v).doubleValue())) throw OverlapLensException
					.inFile(resultJson, "corrected_placements of tile " + oid + " is not 6 finite numbers");
				at[i] = ((Number) v).doubleValue();
			}
			if (!ok) throw OverlapLensException.inFile(resultJson, "corrected_placements of tile " + oid + " is not 6 " +
				"numbers [a, b, c, d, e, f]");
			if (p.patch(oid) != null) out.put(oid, at);
		}
		return out;
	}

	/** result.json's "model" object, with one-line errors for a missing or garbled file. */
	@SuppressWarnings("unchecked")
	static Map<String, Object> readModel(final Path resultJson) {
		return (Map<String, Object>) readRoot(resultJson).get("model");
	}

	/**
	 * A warning when the result.json's verdict (issue 15: fit/Verdict) is not "apply"; an older result.json
	 * without a verdict, none.
	 */
	static void warnUnlessApply(final Map<String, Object> root, final Path resultJson, final Progress progress) {
		if (!(root.get("verdict") instanceof Map)) return;
		final Map<?, ?> v = (Map<?, ?>) root.get("verdict");
		final Object decision = v.get("decision");
		// --prior's verdicts that vouch for the correction written (fit.PriorVerdict)
		if ("apply".equals(decision) || "prior_holds".equals(decision) || "drifted".equals(decision)) return;
		final Object next = v.get("next_step");
		progress.warning(resultJson + "'s verdict is \"" + decision + "\", not \"apply\": the correction may do " +
			"more harm than good" + (next == null ? "" : " (next step: " + next + ")"));
	}

	/** The parsed result.json; it must have a "model" object. */
	@SuppressWarnings("unchecked")
	static Map<String, Object> readRoot(final Path resultJson) {
		final Object root = Json.read(resultJson);
		if (!(root instanceof Map) || !(((Map<String, Object>) root).get("model") instanceof Map))
			throw OverlapLensException.inFile(resultJson, "has no \"model\" object (is it a result.json of estimate or fit?)");
		return (Map<String, Object>) root;
	}
}
