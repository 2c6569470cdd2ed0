package org.overlaplens.io;


import org.overlaplens.render.LensCorrectionSpec;
import org.overlaplens.trakem2.NonLinearTransformFit;
import org.overlaplens.util.Encoder;

/**
 * render_transform.json: the lens correction as a render transform spec (the data string of corrected.xml's
 * NonLinearTransform, under mpicbg's class name, labelled "lens"), for render's transformIdToSpecMap.
 */
public final class RenderTransformJson {

	private RenderTransformJson() {}

	public static Encoder encode(final NonLinearTransformFit.Result fit) {
		return RenderSpecsFile.encode(LensCorrectionSpec.of(fit.transform.format()).toJson());
	}
}
