package org.overlaplens.pipeline;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.overlaplens.OverlapLensException;
import org.overlaplens.io.AtomicFiles;
import org.overlaplens.io.Json;
import org.overlaplens.model.DivisionModel;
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

	/** What apply did. */
	public static final class Summary {
		public final NonLinearTransformFit.Result fit;
		/** Oids of the corrected patches, and those left as they were (source size differs). */
		public final List<String> corrected, skipped;

		Summary(final NonLinearTransformFit.Result fit, final List<String> corrected, final List<String> skipped) {
			this.fit = fit;
			this.corrected = corrected;
			this.skipped = skipped;
		}
	}

	/**
	 * @param forceSize also correct patches whose o_width x o_height differs from the model's tile size
	 * @param log progress and warnings, one line each
	 */
	public static Summary run(final Path project, final Path resultJson, final Path out, final boolean forceSize,
		final int degree, final PrintWriter log)
	{
		if (degree < 1 || degree > 12) throw new OverlapLensException("--degree must be 1..12, is " + degree);
		TrakEM2ProjectWriter.refuseInput(project, out);
		AtomicFiles.refuseInput(resultJson, out, "--model file");
		final Map<String, Object> model = readModel(resultJson);
		final PointMap map = ModelJson.fromJson(model, resultJson);
		final int[] tile = ModelJson.tileSize(model, resultJson);
		if (map instanceof DivisionModel && !((DivisionModel) map).isMonotoneOver(tile[0], tile[1]))
			throw OverlapLensException.inFile(resultJson, "the model folds over within the " + tile[0] + " x " +
				tile[1] + " tile (K r^2 reaches 1); it cannot be written as a correction");

		// render's form of the same correction beside the corrected project
		final Path renderSpec = out.toAbsolutePath().normalize().resolveSibling("render_transform.json");
		TrakEM2ProjectWriter.refuseInput(project, renderSpec);
		AtomicFiles.refuseInput(resultJson, renderSpec, "--model file");
		final Summary s = correct(TrakEM2ProjectReader.read(project), map, String.valueOf(model.get("type")), tile,
			out, forceSize, degree, log);
		RenderTransformJson.write(renderSpec, s.fit);
		log.println("render transform spec -> " + renderSpec);
		log.flush();
		return s;
	}

	/**
	 * The work of apply for a model already in memory (estimate calls this): fits the NonLinearTransform
	 * over the tile and writes it into every patch of that source size.
	 *
	 * @param modelName for the log line only, e.g. "division"
	 */
	public static Summary correct(final TrakEM2Project p, final PointMap map, final String modelName,
		final int[] tile, final Path out, final boolean forceSize, final int degree, final PrintWriter log)
	{
		if (degree < 1 || degree > 12) throw new OverlapLensException("--degree must be 1..12, is " + degree);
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
					log.println(String.format(Locale.ROOT, "warning: patch %s (%s) keeps its coordinate transform and " +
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

		final NonLinearTransformFit.Result fit = NonLinearTransformFit.fit(map, tile[0], tile[1], degree);
		log.println(String.format(Locale.ROOT, "fitted %s of degree %d to the %s model over %d x %d px: " +
			"max error %.3g px, rms %.3g px", NonLinearTransform.CLASS_NAME, degree, modelName, tile[0],
			tile[1], fit.maxErrorPx, fit.rmsErrorPx));
		if (fit.maxErrorPx > 0.1)
			log.println(String.format(Locale.ROOT, "warning: the fit is off by up to %.3g px; try a higher --degree",
				fit.maxErrorPx));
		for (final String oid : skipped) {
			if (unknown.contains(oid)) continue;
			final TrakEM2Patch s = p.patch(oid);
			log.println(String.format(Locale.ROOT, "warning: patch %s (%s) is %d x %d px, not the model's %d x %d; " +
				"left as it is (--force-size corrects it anyway)", s.oid, s.title, s.oWidth, s.oHeight, tile[0], tile[1]));
		}
		for (final TrakEM2Patch s : forced)
			log.println(String.format(Locale.ROOT, "warning: patch %s (%s) is %d x %d px, not the model's %d x %d; " +
				"corrected anyway (--force-size)", s.oid, s.title, s.oWidth, s.oHeight, tile[0], tile[1]));

		final CoordinateTransformSpec ct = CoordinateTransformSpec.ict(NonLinearTransform.CLASS_NAME, fit.transform.format());
		final Map<String, CoordinateTransformSpec> cts = new LinkedHashMap<>();
		for (final String oid : corrected) cts.put(oid, ct);
		TrakEM2ProjectWriter.writeCorrected(p, cts, out);
		log.println("corrected " + corrected.size() + " of " + p.patches().size() + " patches -> " + out);
		log.flush();
		return new Summary(fit, corrected, skipped);
	}

	/** result.json's "model" object, with one-line errors for a missing or garbled file. */
	@SuppressWarnings("unchecked")
	static Map<String, Object> readModel(final Path resultJson) {
		final String text;
		try {
			text = new String(Files.readAllBytes(resultJson), StandardCharsets.UTF_8);
		}
		catch (final IOException e) {
			throw OverlapLensException.inFile(resultJson, "cannot read: " + AtomicFiles.describe(e));
		}
		final Object root;
		try {
			root = Json.parse(text);
		}
		catch (final Json.ParseException e) {
			throw OverlapLensException.inFile(resultJson, "is not valid JSON: " + e.getMessage());
		}
		if (!(root instanceof Map) || !(((Map<String, Object>) root).get("model") instanceof Map))
			throw OverlapLensException.inFile(resultJson, "has no \"model\" object (is it a result.json of estimate or fit?)");
		return (Map<String, Object>) ((Map<String, Object>) root).get("model");
	}
}
