package org.overlaplens.pipeline;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import org.overlaplens.OverlapLensException;
import org.overlaplens.model.AffineFreeCorrection;
import org.overlaplens.model.ModelJson;
import org.overlaplens.model.PointMap;
import org.overlaplens.trakem2.CoordinateTransformSpec;
import org.overlaplens.trakem2.NonLinearTransform;
import org.overlaplens.trakem2.NonLinearTransformFit;
import org.overlaplens.trakem2.TrakEM2Layer;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2Project;
import org.overlaplens.util.NumberText;

/**
 * {@code apply --per-layer}: the pooled result.json of estimate --all-layers for every layer but those whose
 * model differs from the others' (its "layers_differing", see {@link LensByLayer}: a camera moved, refocused
 * or changed mid-dataset); those get their own model, DIR/layer-Z/result.json beside the pooled one.
 */
final class PerLayerModels {

	private PerLayerModels() {}

	/**
	 * Refuses to put a pooled model (estimate --all-layers' result.json) on a layer of {@code p} that its
	 * "layers_differing" names, in one line: that layer's lens differs from the pooled one beyond its
	 * uncertainty, so the pooled model would mis-correct it (issue 27: 12.9 px at a corner against its own
	 * 1.46). {@code --per-layer} (apply) gives it its own model; {@code --allow-differing-layers} puts the pooled
	 * one on it anyway. A result.json without the key (estimate, fit) passes.
	 *
	 * @param command for the message ("apply", "undistort")
	 * @param perLayer whether the command can offer --per-layer
	 */
	static void refuseDiffering(final Map<String, Object> root, final Path resultJson, final TrakEM2Project p,
		final String command, final boolean perLayer)
	{
		final Object list = root.get("layers_differing");
		if (!(list instanceof List)) return;
		final List<String> hit = new ArrayList<>();
		String folder = null;
		for (final Object o : (List<?>) list) {
			if (!(o instanceof Number)) continue;
			final double z = ((Number) o).doubleValue();
			for (final TrakEM2Layer l : p.layers()) if (l.z == z && !l.patches().isEmpty()) {
				hit.add(NumberText.integerOrShortest(z));
				if (folder == null) folder = AllLayersEstimate.layerFolder(z);
			}
		}
		if (hit.isEmpty()) return;
		throw OverlapLensException.inFile(resultJson, "is a pooled model, and its \"layers_differing\" names layer" +
			(hit.size() == 1 ? " z=" : "s z=") + String.join(", ", hit) + " of " + p.file.getFileName() + ", whose lens " +
			"differs from the pooled one; " + command + " would mis-correct " + (hit.size() == 1 ? "it" : "them") + ": " +
			(perLayer ? "pass --per-layer to correct " + (hit.size() == 1 ? "it" : "each") + " with its own model (" +
				folder + "/result.json), or " : "use the layer's own model (" + folder + "/result.json), or pass ") +
			"--allow-differing-layers to put the pooled model on " + (hit.size() == 1 ? "it" : "them") + " anyway");
	}

	/**
	 * The NonLinearTransform of each differing layer's own model, for each of its patches (oid); empty when
	 * no layer differs.
	 *
	 * @param root the pooled result.json (read from {@code resultJson})
	 * @param tile the pooled model's tile size: every layer's model must have it (one camera)
	 */
	static Map<String, CoordinateTransformSpec> transforms(final Map<String, Object> root, final Path resultJson,
		final TrakEM2Project p, final int[] tile, final int degree, final Progress progress)
	{
		final Object list = root.get("layers_differing");
		if (!(list instanceof List)) throw OverlapLensException.badOption("--per-layer needs the result.json of " +
			"estimate --all-layers (with \"layers_differing\"); " + resultJson + " has none");
		final Map<String, CoordinateTransformSpec> out = new LinkedHashMap<>();
		final List<String> own = new ArrayList<>();
		for (final Object o : (List<?>) list) {
			if (!(o instanceof Number)) throw OverlapLensException.inFile(resultJson, "\"layers_differing\" holds " + o +
				", not a z");
			final double z = ((Number) o).doubleValue();
			final Path file = resultJson.toAbsolutePath().getParent().resolve(AllLayersEstimate.layerFolder(z)).resolve("result.json");
			if (!Files.isRegularFile(file)) throw OverlapLensException.inFile(file, "is missing: layer z=" + NumberText
				.integerOrShortest(z) + " differs from the pooled model, and --per-layer corrects it with its own");
			final Map<String, Object> model = ApplyPipeline.readModel(file);
			final PointMap fitted = ModelJson.fromJson(model, file);
			final int[] size = ModelJson.tileSize(model, file);
			if (!Arrays.equals(size, tile)) throw OverlapLensException.inFile(file, "is a model of " + size[0] + " x " +
				size[1] + " px tiles, the pooled one of " + tile[0] + " x " + tile[1]);
			final String fold = ModelJson.lensModel(model, file).foldProblem();
			if (fold != null) throw OverlapLensException.inFile(file, fold + "; it cannot be written as a correction");
			// as the pooled one: written without its affine part
			final PointMap map = AffineFreeCorrection.of(fitted, size[0], size[1]);
			TrakEM2Layer layer = null;
			for (final TrakEM2Layer l : p.layers()) if (l.z == z) layer = l;
			if (layer == null) {
				progress.warning(String.format(Locale.ROOT, "layer z=%s of %s is not in %s; its model is not used",
					NumberText.integerOrShortest(z), resultJson, p.file));
				continue;
			}
			final NonLinearTransformFit.Result fit = NonLinearTransformFit.fit(map, tile[0], tile[1], degree);
			final CoordinateTransformSpec ct = CoordinateTransformSpec.ict(NonLinearTransform.CLASS_NAME, fit.transform
				.format());
			for (final TrakEM2Patch patch : layer.patches()) out.put(patch.oid, ct);
			own.add(NumberText.integerOrShortest(z) + " (" + file + ", max fit error " + NumberText.significant(
				fit.maxErrorPx, 3) + " px)");
		}
		progress.stage(ApplyPipeline.STAGE, own.isEmpty() ? "--per-layer: no layer differs, every layer gets the pooled " +
			"model" : "--per-layer: layers with their own model: " + String.join(", ", own));
		return out;
	}
}
