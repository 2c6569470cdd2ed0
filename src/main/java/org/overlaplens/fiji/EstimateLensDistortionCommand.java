package org.overlaplens.fiji;

import java.io.File;

import org.overlaplens.pipeline.EstimateOptions;
import org.overlaplens.pipeline.EstimatePipeline;
import org.overlaplens.pipeline.EstimateResult;
import org.overlaplens.pipeline.SweepRange;
import org.scijava.command.Command;
import org.scijava.plugin.Parameter;
import org.scijava.plugin.Plugin;
import org.scijava.widget.FileWidget;

/**
 * Plugins > Transform > Overlap Lens > Estimate Lens Distortion... - the {@code estimate} command of the
 * command line, with the same option names, so macros and headless runs read like the CLI.
 */
@Plugin(type = Command.class, menuPath = "Plugins>Transform>Overlap Lens>Estimate Lens Distortion...")
public class EstimateLensDistortionCommand extends OverlapLensCommand {

	@Parameter(label = "TrakEM2 project (.xml)", style = FileWidget.OPEN_STYLE)
	private File project;

	@Parameter(label = "Output folder", style = FileWidget.DIRECTORY_STYLE)
	private File outputDir;

	@Parameter(label = "Tiles (indices, first = fixed; empty = all)", required = false)
	private String tiles = "";

	@Parameter(label = "Layer z (empty = first with two patches)", required = false)
	private String layer = "";

	@Parameter(label = "Descriptor distance threshold t (OpenCV units)", min = "1")
	private double norm = 200;

	@Parameter(label = "Matching window w (px)", min = "1")
	private double window = 10;

	@Parameter(label = "Model", choices = { "division", "division2", "brown", "polynomial", "auto" })
	private String model = "division";

	@Parameter(label = "Objective", choices = { "reprojection", "paper" })
	private String objective = "reprojection";

	@Parameter(label = "Regularizer (paper objective)", choices = { "none", "r1", "r2", "r4" })
	private String regularizer = "none";

	@Parameter(label = "Regularizer weight lambda")
	private double lambda = 1;

	@Parameter(label = "Tile model", choices = { "translation", "rigid", "similarity", "affine" })
	private String tileModel = "translation";

	@Parameter(label = "Offset sweep dx START:STOP:STEP (empty = none)", required = false)
	private String sweepDx = "";

	@Parameter(label = "Offset sweep dy START:STOP:STEP (empty = none)", required = false)
	private String sweepDy = "";

	@Parameter(label = "Threads (0 = all cores)", min = "0")
	private int threads = 0;

	@Override
	protected void execute() {
		final EstimateOptions o = new EstimateOptions();
		o.project = project.toPath();
		o.outDir = outputDir.toPath();
		o.tiles = parseTiles(tiles);
		if (layer != null && !layer.trim().isEmpty()) {
			try {
				o.layer = Double.valueOf(layer.trim());
			}
			catch (final NumberFormatException e) {
				throw new org.overlaplens.OverlapLensException("layer '" + layer + "' is not a z value");
			}
		}
		o.norm = norm;
		o.window = window;
		o.model = model;
		o.objective = objective;
		o.regularizer = regularizer;
		o.lambda = lambda;
		o.tileModel = tileModel;
		final boolean dx = sweepDx != null && !sweepDx.trim().isEmpty(), dy = sweepDy != null && !sweepDy.trim().isEmpty();
		if (dx != dy) throw new org.overlaplens.OverlapLensException("sweepDx and sweepDy go together");
		if (dx) {
			o.sweepDx = SweepRange.parse("sweepDx", sweepDx.trim());
			o.sweepDy = SweepRange.parse("sweepDy", sweepDy.trim());
		}
		if (threads > 0) o.threads = threads;
		o.commandLine = java.util.Arrays.asList("run(\"Estimate Lens Distortion...\", \"project=[" + project +
			"] outputdir=[" + outputDir + "] tiles=[" + nz(tiles) + "] layer=[" + nz(layer) + "] norm=" + norm +
			" window=" + window + " model=" + model + " objective=" + objective + " regularizer=" + regularizer +
			" lambda=" + lambda + " tilemodel=" + tileModel + " sweepdx=[" + nz(sweepDx) + "] sweepdy=[" + nz(sweepDy) +
			"] threads=" + threads + "\");");
		final EstimateResult result = new EstimatePipeline(o, progress()).run();
		show(result.figures(), result.tables());
		log().info("Overlap Lens: report written to " + result.report());
	}

	private static String nz(final String s) {
		return s == null ? "" : s.trim();
	}

	static int[] parseTiles(final String text) {
		if (text == null || text.trim().isEmpty()) return null;
		final String[] f = text.trim().split("\\s*,\\s*");
		final int[] t = new int[f.length];
		for (int i = 0; i < f.length; i++) {
			try {
				t[i] = Integer.parseInt(f[i]);
			}
			catch (final NumberFormatException e) {
				throw new org.overlaplens.OverlapLensException("tiles '" + text + "': expected indices like 0,1,2,3");
			}
		}
		return t;
	}
}
