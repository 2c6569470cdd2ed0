package org.overlaplens.fiji;

import java.io.File;

import org.overlaplens.OverlapLensException;
import org.overlaplens.fit.FitOptionSpecs;
import org.overlaplens.pipeline.ApplyOptionSpecs;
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

	/** The command line's defaults. */
	private static final ApplyPipeline.Options DEFAULTS = new ApplyPipeline.Options();

	// Labels and tooltips are the options model's (ApplyOptionSpecs.SET: its Fiji constants, SciJava reads
	// annotations); each field is named as its option (fiji.ModelParameters). required = false: SciJava would cancel
	// a macro call without one silently, before run(); execute() names a missing one.

	@Parameter(label = ApplyOptionSpecs.Fiji.PROJECT, style = FileWidget.OPEN_STYLE, persist = false,
		required = false, description = ApplyOptionSpecs.Fiji.PROJECT_TIP)
	private File project;

	@Parameter(label = ApplyOptionSpecs.Fiji.MODEL, style = FileWidget.OPEN_STYLE, persist = false,
		required = false, description = ApplyOptionSpecs.Fiji.MODEL_TIP)
	private File model;

	@Parameter(label = ApplyOptionSpecs.Fiji.OUT, style = FileWidget.SAVE_STYLE, persist = false, required = false,
		description = ApplyOptionSpecs.Fiji.OUT_TIP)
	private File out;

	@Parameter(label = ApplyOptionSpecs.Fiji.REPLACE, description = ApplyOptionSpecs.Fiji.REPLACE_TIP)
	private boolean replace = DEFAULTS.replace;

	@Parameter(label = ApplyOptionSpecs.Fiji.APPEND, description = ApplyOptionSpecs.Fiji.APPEND_TIP)
	private boolean append = DEFAULTS.append;

	@Parameter(label = ApplyOptionSpecs.Fiji.KEEP_POSITIONS, description = ApplyOptionSpecs.Fiji.KEEP_POSITIONS_TIP)
	private boolean keepPositions = DEFAULTS.keepPositions;

	@Parameter(label = ApplyOptionSpecs.Fiji.FORCE_SIZE, description = ApplyOptionSpecs.Fiji.FORCE_SIZE_TIP)
	private boolean forceSize = DEFAULTS.forceSize;

	@Parameter(label = ApplyOptionSpecs.Fiji.PER_LAYER, description = ApplyOptionSpecs.Fiji.PER_LAYER_TIP)
	private boolean perLayer = DEFAULTS.perLayer;

	@Parameter(label = ApplyOptionSpecs.Fiji.ALLOW_DIFFERING_LAYERS, description =
		ApplyOptionSpecs.Fiji.ALLOW_DIFFERING_LAYERS_TIP)
	private boolean allowDifferingLayers = DEFAULTS.allowDifferingLayers;

	@Parameter(label = ApplyOptionSpecs.Fiji.DEGREE, min = "" + FitOptionSpecs.MIN_DEGREE, max = "" +
		FitOptionSpecs.MAX_DEGREE, description = ApplyOptionSpecs.Fiji.DEGREE_TIP)
	private int degree = DEFAULTS.degree;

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
		final ApplyPipeline.Summary s = ApplyPipeline.run(options(), progress());
		log().info("Overlap Lens: corrected " + s.corrected.size() + " patches -> " + out);
	}

	/** The parameters as apply's options (errors name the parameters here). */
	ApplyPipeline.Options options() {
		final ApplyPipeline.Options o = ModelParameters.into(this, ApplyOptionSpecs.SET, new ApplyPipeline.Options());
		o.force = false; // never overwrite from Fiji: choose a new file
		return o;
	}
}
