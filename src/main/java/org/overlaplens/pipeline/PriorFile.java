package org.overlaplens.pipeline;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import org.overlaplens.OverlapLensException;
import org.overlaplens.io.LensCalibrationFile;
import org.overlaplens.model.LensModel;
import org.overlaplens.model.LensPrior;
import org.overlaplens.model.ModelJson;
import org.overlaplens.model.PolynomialModel;
import org.overlaplens.model.PriorDeviationModel;
import org.overlaplens.trakem2.NonLinearTransform;
import org.overlaplens.util.AtomicFiles;
import org.overlaplens.util.Json;

/**
 * {@code --prior FILE} (issue 30): reads an earlier calibration, by its content -
 * <ul>
 * <li>"result": an earlier result.json (its "model", any family; the frame is its tile_size);</li>
 * <li>"render": a render transform spec holding a {@code mpicbg.trakem2.transform.NonLinearCoordinateTransform}
 * (or {@code lenscorrection.NonLinearTransform}), alone, in a list with its AffineModel2D, or a collection of
 * calibrations ({@link LensCalibrationFile}; FILE.json#N picks the N-th, default the first);</li>
 * <li>"trakem2": a text file holding a NonLinearTransform data string (docs/trakem2.md).</li>
 * </ul>
 * Every problem is one line naming the file.
 */
public final class PriorFile {

	private PriorFile() {}

	/** Degree of the polynomial a non-polynomial result.json prior (division, brown) is approximated by. */
	static final int APPROXIMATION_DEGREE = 7;

	public static LensPrior read(final String nameAndIndex) {
		final int hash = nameAndIndex.lastIndexOf('#');
		final Path file = Path.of(hash < 0 ? nameAndIndex : nameAndIndex.substring(0, hash));
		if (!Files.isRegularFile(file)) throw OverlapLensException.inFile(file, "--prior: no such file");
		final String text;
		try {
			text = new String(Files.readAllBytes(file), StandardCharsets.UTF_8).trim();
		}
		catch (final IOException e) {
			throw OverlapLensException.inFile(file, "cannot read the prior: " + AtomicFiles.describe(e));
		}
		if (text.startsWith("{") || text.startsWith("[")) {
			final Object root = Json.read(file);
			if (root instanceof Map && ((Map<?, ?>) root).get("model") instanceof Map) {
				@SuppressWarnings("unchecked")
				final Map<String, Object> m = (Map<String, Object>) ((Map<?, ?>) root).get("model");
				final LensModel model = ModelJson.lensModel(m, file);
				final int degree = model instanceof PolynomialModel ? ((PolynomialModel) model).degree() :
					model instanceof PriorDeviationModel ? ((PriorDeviationModel) model).updated().degree() :
						APPROXIMATION_DEGREE;
				return new LensPrior(nameAndIndex, "result", model, model.width, model.height, degree);
			}
			final LensCalibrationFile.Calibration c;
			if (hash < 0) {
				final List<LensCalibrationFile.Calibration> all = LensCalibrationFile.read(file);
				c = all.get(0);
			}
			else c = LensCalibrationFile.select(nameAndIndex);
			return new LensPrior(nameAndIndex, "render", c.transform, c.transform.width(), c.transform.height(), c
				.transform.degree());
		}
		final NonLinearTransform t;
		try {
			t = NonLinearTransform.parse(text);
		}
		catch (final IllegalArgumentException e) {
			throw OverlapLensException.inFile(file, "neither a result.json, a render transform spec nor a " +
				"NonLinearTransform data string: " + e.getMessage());
		}
		if (t.width() < 2 || t.height() < 2) throw OverlapLensException.inFile(file, "the data string has no frame size (" +
			t.width() + "x" + t.height() + ")");
		return new LensPrior(nameAndIndex, "trakem2", t, t.width(), t.height(), t.degree());
	}
}
