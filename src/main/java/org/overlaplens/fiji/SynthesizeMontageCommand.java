package org.overlaplens.fiji;

import java.io.File;

import org.overlaplens.pipeline.SynthOptionSpecs;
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

	// Labels and tooltips are the options model's (SynthOptionSpecs.SET: its Fiji constants, SciJava reads
	// annotations); each field is named as its option (fiji.ModelParameters); an empty text is the option's default.
	// required = false: SciJava would cancel a macro call without it silently, before run(); execute() names it.
	@Parameter(label = SynthOptionSpecs.Fiji.OUT, style = FileWidget.DIRECTORY_STYLE, persist = false, required = false,
		description = SynthOptionSpecs.Fiji.OUT_TIP)
	private File out;

	@Parameter(label = SynthOptionSpecs.Fiji.TILE, min = "" + SynthOptionSpecs.MIN_TILE, max = "" +
		SynthOptionSpecs.MAX_TILE, description = SynthOptionSpecs.Fiji.TILE_TIP)
	private int tile = DEFAULTS.tile;

	@Parameter(label = SynthOptionSpecs.Fiji.TILE_HEIGHT, min = "0", max = "" + SynthOptionSpecs.MAX_TILE,
		description = SynthOptionSpecs.Fiji.TILE_HEIGHT_TIP)
	private int tileHeight = 0;

	@Parameter(label = SynthOptionSpecs.Fiji.LAYOUT, description = SynthOptionSpecs.Fiji.LAYOUT_TIP)
	private String layout = DEFAULTS.columns + "x" + DEFAULTS.rows;

	@Parameter(label = SynthOptionSpecs.Fiji.K, required = false, description = SynthOptionSpecs.Fiji.K_TIP)
	private String k = "";

	@Parameter(label = SynthOptionSpecs.Fiji.CENTER, required = false, description = SynthOptionSpecs.Fiji.CENTER_TIP)
	private String center = "";

	@Parameter(label = SynthOptionSpecs.Fiji.NOISE, min = "0", max = "1", description = SynthOptionSpecs.Fiji.NOISE_TIP)
	private double noise = DEFAULTS.noise;

	@Parameter(label = SynthOptionSpecs.Fiji.OFFSET_ERROR, min = "0", description = SynthOptionSpecs.Fiji.OFFSET_ERROR_TIP)
	private double offsetError = DEFAULTS.offsetError;

	@Parameter(label = SynthOptionSpecs.Fiji.BIT_DEPTH, choices = { "8", "16" }, description =
		SynthOptionSpecs.Fiji.BIT_DEPTH_TIP)
	private String bitDepth = String.valueOf(DEFAULTS.bitDepth);

	@Parameter(label = SynthOptionSpecs.Fiji.SEED, description = SynthOptionSpecs.Fiji.SEED_TIP)
	private long seed = DEFAULTS.seed;

	@Parameter(label = SynthOptionSpecs.Fiji.DISTORTION, required = false, persist = false, description =
		SynthOptionSpecs.Fiji.DISTORTION_TIP)
	private String distortion = "";

	@Parameter(label = SynthOptionSpecs.Fiji.OVERLAP, required = false, description = SynthOptionSpecs.Fiji.OVERLAP_TIP)
	private String overlap = "";

	@Parameter(label = SynthOptionSpecs.Fiji.FORCE, description = SynthOptionSpecs.Fiji.FORCE_TIP)
	private boolean force = false;

	@Override
	protected String title() {
		return "Make Synthetic Montage";
	}

	@Override
	protected void execute() {
		if (DefaultOutput.unset(out)) throw org.overlaplens.OverlapLensException.badOption("out is required: the folder " +
			"for the tiles, project.xml and truth.json, e.g. out=[/data/synth]");
		final SynthPipeline.Options o = options();
		final org.overlaplens.pipeline.Progress progress = progress();
		progress.stage("synth", "rendering " + layout + " tiles of " + tile + " px into " + out);
		final SynthPipeline.Result r = SynthPipeline.run(o, progress);
		log().info("Overlap Lens: " + r.summary());
	}

	/** The parameters as synth's options (errors name the parameters here). */
	SynthPipeline.Options options() {
		final SynthPipeline.Options o = ModelParameters.into(this, SynthOptionSpecs.SET, new SynthPipeline.Options());
		// 0 (the dialog's "square tiles") is no height, as --tile-height left out
		if (tileHeight <= 0) o.tileHeight = null;
		return o;
	}
}
