package org.overlaplens.io;

import java.util.LinkedHashMap;
import java.util.Map;

import org.overlaplens.trakem2.NonLinearTransform;
import org.overlaplens.trakem2.NonLinearTransformFit;

/** result.json's "nonlinear_transform" entry: what TrakEM2 gets, and how closely it follows the model. */
public final class NonLinearTransformJson {

	private NonLinearTransformJson() {}

	public static Map<String, Object> of(final NonLinearTransformFit.Result fit) {
		final Map<String, Object> m = new LinkedHashMap<>();
		m.put("class", NonLinearTransform.CLASS_NAME);
		m.put("data", fit.transform.format());
		m.put("degree", fit.transform.degree());
		m.put("max_fit_error_px", fit.maxErrorPx);
		m.put("rms_fit_error_px", fit.rmsErrorPx);
		return m;
	}
}
