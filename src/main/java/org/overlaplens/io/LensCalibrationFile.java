package org.overlaplens.io;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Map;

import org.overlaplens.OverlapLensException;
import org.overlaplens.trakem2.NonLinearTransform;
import org.overlaplens.util.Json;

/**
 * The lens calibrations in a JSON file of render transform specs (synth --distortion FILE.json[#index]):
 * every leaf {"className": NonLinearCoordinateTransform or lenscorrection.NonLinearTransform,
 * "dataString": ...} anywhere in the file, in document order - a single leaf spec, a list spec, render's
 * resolved transforms or a {"calibrations": [{"content": {...}}]} collection (the form production TEMCA lens
 * calibrations are kept in). Each is labelled by the "id" of the nearest object around it
 * that has one. Other transforms of a list (render's trailing AffineModel2D) are left out: they are affine.
 */
public final class LensCalibrationFile {

	/** One calibration: its place in the file, label, class and parsed data string. */
	public static final class Calibration {
		public final int index;
		public final String id, className, dataString;
		public final NonLinearTransform transform;

		Calibration(final int index, final String id, final String className, final String dataString,
			final NonLinearTransform transform)
		{
			this.index = index;
			this.id = id;
			this.className = className;
			this.dataString = dataString;
			this.transform = transform;
		}
	}

	private LensCalibrationFile() {}

	/** Every calibration in the file, in document order; refuses a file with none. */
	public static List<Calibration> read(final Path file) {
		final Object root = Json.read(file);
		final List<Calibration> out = new ArrayList<>();
		collect(root, null, file, out);
		if (out.isEmpty())
			throw OverlapLensException.inFile(file, "holds no " + NonLinearTransform.MPICBG_CLASS_NAME + " or " +
				NonLinearTransform.CLASS_NAME + " with a dataString");
		return Collections.unmodifiableList(out);
	}

	/**
	 * "FILE.json#index" (index from 0; without it the first) as the calibration. The index counts the
	 * calibrations of {@link #read}.
	 */
	public static Calibration select(final String fileAndIndex) {
		final int hash = fileAndIndex.lastIndexOf('#');
		final Path file = Path.of(hash < 0 ? fileAndIndex : fileAndIndex.substring(0, hash));
		int index = 0;
		if (hash >= 0) {
			final String s = fileAndIndex.substring(hash + 1).trim();
			try {
				index = Integer.parseInt(s);
			}
			catch (final NumberFormatException e) {
				throw OverlapLensException.badOption("--distortion FILE.json#INDEX needs an integer index, not '" + s + "'");
			}
		}
		final List<Calibration> all = read(file);
		if (index < 0 || index >= all.size())
			throw OverlapLensException.badOption("--distortion " + file + " holds " + all.size() + " calibration" +
				(all.size() == 1 ? "" : "s") + " (#0.." + (all.size() - 1) + "), not #" + index);
		return all.get(index);
	}

	private static void collect(final Object node, final String id, final Path file, final List<Calibration> out) {
		if (node instanceof List) {
			for (final Object o : (List<?>) node) collect(o, id, file, out);
			return;
		}
		if (!(node instanceof Map)) return;
		final Map<?, ?> m = (Map<?, ?>) node;
		final String here = m.get("id") instanceof String ? (String) m.get("id") : id;
		final Object cls = m.get("className"), data = m.get("dataString");
		if ((NonLinearTransform.MPICBG_CLASS_NAME.equals(cls) || NonLinearTransform.CLASS_NAME.equals(cls)) &&
			data instanceof String)
		{
			final NonLinearTransform t;
			try {
				t = NonLinearTransform.parse((String) data);
			}
			catch (final IllegalArgumentException e) {
				throw OverlapLensException.inFile(file, "calibration #" + out.size() + (here == null ? "" : " (" + here + ")") +
					": " + e.getMessage());
			}
			if (t.width() < 2 || t.height() < 2)
				throw OverlapLensException.inFile(file, "calibration #" + out.size() + " has no frame size (" + t.width() +
					"x" + t.height() + ")");
			out.add(new Calibration(out.size(), here, (String) cls, (String) data, t));
			return;
		}
		for (final Object v : m.values()) collect(v, here, file, out);
	}
}
