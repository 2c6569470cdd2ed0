package org.overlaplens.fiji;

import java.io.File;

import org.overlaplens.fit.FitOptions;
import org.overlaplens.pipeline.ApplyPipeline;
import org.scijava.command.Command;
import org.scijava.plugin.Parameter;
import org.scijava.plugin.Plugin;
import org.scijava.widget.FileWidget;

/**
 * Plugins > Transform > Overlap Lens > Apply Lens Correction to TrakEM2 Project... - the {@code apply}
 * command: writes the correction of a result.json into every patch of the camera's tile size, as a new
 * project file (the input is never modified).
 */
@Plugin(type = Command.class, menuPath = "Plugins>Transform>Overlap Lens>Apply Lens Correction to TrakEM2 Project...")
public class ApplyLensCorrectionCommand extends OverlapLensCommand {

	@Parameter(label = "TrakEM2 project (.xml)", style = FileWidget.OPEN_STYLE)
	private File project;

	@Parameter(label = "Overlap Lens result.json", style = FileWidget.OPEN_STYLE)
	private File model;

	@Parameter(label = "Corrected project (.xml)", style = FileWidget.SAVE_STYLE)
	private File output;

	@Parameter(label = "Also correct patches of another size")
	private boolean forceSize = false;

	@Parameter(label = "Degree of the NonLinearTransform", min = "1", max = "12")
	private int degree = new FitOptions().degree;

	@Override
	protected void execute() {
		final ApplyPipeline.Summary s = ApplyPipeline.run(project.toPath(), model.toPath(), output.toPath(), forceSize,
			degree, progress());
		log().info("Overlap Lens: corrected " + s.corrected.size() + " patches -> " + output);
	}
}
