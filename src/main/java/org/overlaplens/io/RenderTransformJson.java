package org.overlaplens.io;

import java.nio.file.Path;

import org.overlaplens.render.LensCorrectionSpec;
import org.overlaplens.trakem2.NonLinearTransformFit;

/**
 * render_transform.json: the lens correction as a render transform spec (the data string of corrected.xml's
 * NonLinearTransform, under mpicbg's class name, labelled "lens"), for render's transformIdToSpecMap.
 */
public final class RenderTransformJson {

	private RenderTransformJson() {}

	public static void write(final Path file, final NonLinearTransformFit.Result fit) {
		RenderSpecsFile.write(file, LensCorrectionSpec.of(fit.transform.format()).toJson());
	}
}
