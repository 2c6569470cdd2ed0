package org.overlaplens.fiji;

import java.io.File;

import org.overlaplens.OverlapLensException;
import org.overlaplens.fit.FitOptions;
import org.overlaplens.pipeline.ApplyPipeline;
import org.scijava.command.Command;
import org.scijava.plugin.Parameter;
import org.scijava.plugin.Plugin;
import org.scijava.widget.FileWidget;

/**
 * Plugins > Transform > Overlap Lens > Apply Lens Correction to TrakEM2 Project... - the {@code apply}
 * command with its guards: writes the correction of a result.json into every patch of the camera's tile size,
 * as a new project file {@code out} that must not exist yet (the input is never modified, nothing is
 * overwritten); a patch that already has a lens correction makes it refuse unless {@code replace} or
 * {@code append}. Project, result and output are never remembered between runs.
 */
@Plugin(type = Command.class, menuPath = "Plugins>Transform>Overlap Lens>Apply Lens Correction to TrakEM2 Project...")
public class ApplyLensCorrectionCommand extends OverlapLensCommand {

	@Parameter(label = "TrakEM2 project (.xml)", style = FileWidget.OPEN_STYLE, persist = false,
		required = false, description = "The project to correct (never modified).")
	private File project;

	@Parameter(label = "Overlap Lens result.json", style = FileWidget.OPEN_STYLE, persist = false,
		required = false, description = "The result.json of Estimate Lens Distortion (or the command line's estimate or fit).")
	private File model;

	@Parameter(label = "Corrected project (.xml, new file; empty = PROJECT-corrected.xml)", style =
		FileWidget.SAVE_STYLE, persist = false, required = false, description = "The corrected copy of the project; " +
			"must not exist yet (with CORRECTED.render_transform.json beside it). Empty: a new file beside the project " +
			"(project-corrected.xml, project-corrected-2.xml, ...).")
	private File out;

	@Parameter(label = "Replace an existing lens correction", description = "Patches that already have a lens " +
		"correction: swap it for the new one (otherwise apply refuses, naming the patch).")
	private boolean replace = false;

	@Parameter(label = "Append to an existing lens correction", description = "Patches that already have a lens " +
		"correction: add the new one after it (otherwise apply refuses, naming the patch).")
	private boolean append = false;

	@Parameter(label = "Keep the patches' positions", description = "Keep the project's tile positions instead of " +
		"moving the tiles the estimate placed to its fitted placements (for those who re-run the montage anyway).")
	private boolean keepPositions = false;

	@Parameter(label = "Also correct patches of another size", description = "Correct patches whose size differs " +
		"from the model's tile size too (the polynomial extrapolates there).")
	private boolean forceSize = false;

	@Parameter(label = "Each differing layer its own model", description = "The model is the pooled result.json " +
		"of estimate --all-layers: the layers its \"layers_differing\" names get their own model, " +
		"layer-Z/result.json beside it; every other layer the pooled one.")
	private boolean perLayer = false;

	@Parameter(label = "Pooled model on differing layers too", description = "The model is a pooled result.json " +
		"whose \"layers_differing\" names layers of the project: put the pooled model on them anyway (refused " +
		"otherwise).")
	private boolean allowDifferingLayers = false;

	@Parameter(label = "Degree of the NonLinearTransform", min = "1", max = "12", description = "Polynomial degree " +
		"of the correction written to TrakEM2.")
	private int degree = new FitOptions().degree;

	@Override
	protected String title() {
		return "Apply Lens Correction";
	}

	@Override
	protected void execute() {
		// required = false above: SciJava would cancel a macro call without them silently, before run()
		if (DefaultOutput.unset(project)) throw OverlapLensException.badOption("project is required: the TrakEM2 project (.xml) " +
			"to correct, e.g. project=[/data/project.xml]");
		if (DefaultOutput.unset(model)) throw OverlapLensException.badOption("model is required: the result.json of Estimate Lens " +
			"Distortion, e.g. model=[/data/project-lens/result.json]");
		if (DefaultOutput.unset(out)) {
			out = DefaultOutput.besideProject(project, "-corrected", ".xml");
			log().info("Overlap Lens: no corrected project given (out); writing " + out);
		}
		// the command line's --force has no counterpart here: say so instead of pointing at it
		for (final java.nio.file.Path f : new java.nio.file.Path[] { out.toPath(), ApplyPipeline.renderSpecBeside(out
			.toPath()) })
			if (java.nio.file.Files.exists(f, java.nio.file.LinkOption.NOFOLLOW_LINKS)) throw OverlapLensException.inFile(
				f, "exists already; choose a new file for out (this command never overwrites)");
		final ApplyPipeline.Options o = new ApplyPipeline.Options();
		o.replace = replace;
		o.append = append;
		o.keepPositions = keepPositions;
		o.perLayer = perLayer;
		o.allowDifferingLayers = allowDifferingLayers;
		o.force = false; // never overwrite from Fiji: choose a new file
		final ApplyPipeline.Summary s = ApplyPipeline.run(project.toPath(), model.toPath(), out.toPath(), forceSize,
			degree, o, progress());
		log().info("Overlap Lens: corrected " + s.corrected.size() + " patches -> " + out);
	}
}
