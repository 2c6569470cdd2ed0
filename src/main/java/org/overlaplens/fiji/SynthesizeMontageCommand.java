package org.overlaplens.fiji;

import java.io.File;

import org.overlaplens.pipeline.SynthPipeline;
import org.scijava.command.Command;
import org.scijava.plugin.Parameter;
import org.scijava.plugin.Plugin;
import org.scijava.widget.FileWidget;

/**
 * Plugins > Transform > Overlap Lens > Make Synthetic Montage... - the {@code synth} command: tiles with a
 * known lens distortion and offsets, a TrakEM2 project and truth.json, to check the method on one's own
 * tile geometry before trusting it on real data.
 */
@Plugin(type = Command.class, menuPath = "Plugins>Transform>Overlap Lens>Make Synthetic Montage...")
public class SynthesizeMontageCommand extends OverlapLensCommand {

	/** The command line's defaults. */
	private static final SynthPipeline.Options DEFAULTS = new SynthPipeline.Options();

	// required = false: SciJava would cancel a macro call without it silently, before run(); execute() names it
	@Parameter(label = "Output folder", style = FileWidget.DIRECTORY_STYLE, persist = false, required = false,
		description = "Where the tiles, project.xml and truth.json go.")
	private File out;

	@Parameter(label = "Tile size (px)", min = "64")
	private int tile = DEFAULTS.tile;

	@Parameter(label = "Tile height (px; 0 = square tiles)", min = "0")
	private int tileHeight = 0;

	@Parameter(label = "Layout (columns x rows)")
	private String layout = DEFAULTS.columns + "x" + DEFAULTS.rows;

	@Parameter(label = "K (px^-2; empty = the report's regime)", required = false)
	private String k = "";

	@Parameter(label = "Centre X,Y (px; empty = a few percent off the middle)", required = false)
	private String center = "";

	@Parameter(label = "Noise (fraction of the grey range)", min = "0")
	private double noise = DEFAULTS.noise;

	@Parameter(label = "Offset error in the project (px)", min = "0")
	private double offsetError = DEFAULTS.offsetError;

	@Parameter(label = "Bit depth", choices = { "8", "16" })
	private String bitDepth = String.valueOf(DEFAULTS.bitDepth);

	@Parameter(label = "Seed")
	private long seed = DEFAULTS.seed;

	@Parameter(label = "Real lens calibration FILE.json[#index] (empty = the division model above)", required = false,
		persist = false, description = "Render through the N-th lens calibration of a render transform spec file " +
			"instead of the division model.")
	private String distortion = "";

	@Parameter(label = "Overlap (fraction of the tile; empty = the default layouts)", required = false)
	private String overlap = "";

	@Parameter(label = "Overwrite an existing project")
	private boolean force = false;

	@Override
	protected String title() {
		return "Make Synthetic Montage";
	}

	@Override
	protected void execute() {
		final SynthPipeline.Options o = new SynthPipeline.Options();
		if (DefaultOutput.unset(out)) throw org.overlaplens.OverlapLensException.badOption("out is required: the folder " +
			"for the tiles, project.xml and truth.json, e.g. out=[/data/synth]");
		o.out = out.toPath();
		o.tile = tile;
		if (tileHeight > 0) o.tileHeight = tileHeight;
		final int[] cr = SynthPipeline.parseLayout(layout);
		o.columns = cr[0];
		o.rows = cr[1];
		if (k != null && !k.trim().isEmpty()) {
			try {
				o.k = Double.valueOf(k.trim());
			}
			catch (final NumberFormatException e) {
				throw new org.overlaplens.OverlapLensException("K '" + k + "' is not a number");
			}
		}
		if (center != null && !center.trim().isEmpty()) o.center = SynthPipeline.parsePair(center, "center");
		o.noise = noise;
		o.offsetError = offsetError;
		o.bitDepth = Integer.parseInt(bitDepth);
		o.seed = seed;
		o.force = force;
		if (distortion != null && !distortion.trim().isEmpty()) o.distortion = distortion.trim();
		if (overlap != null && !overlap.trim().isEmpty()) {
			try {
				o.overlap = Double.valueOf(overlap.trim());
			}
			catch (final NumberFormatException e) {
				throw org.overlaplens.OverlapLensException.badOption("overlap '" + overlap + "' is not a number");
			}
		}
		final org.overlaplens.pipeline.Progress progress = progress();
		progress.stage("synth", "rendering " + layout + " tiles of " + tile + " px into " + out);
		final SynthPipeline.Result r = SynthPipeline.run(o, progress);
		log().info("Overlap Lens: " + r.summary());
	}
}
