package org.overlaplens.cli;

import java.nio.file.Path;
import java.util.concurrent.Callable;

import org.overlaplens.pipeline.SynthPipeline;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import picocli.CommandLine.Model.CommandSpec;

@Command(name = "synth", mixinStandardHelpOptions = true,
	description = "Writes a synthetic montage with known distortion and offsets (tiles, TrakEM2 project, truth.json).")
public final class SynthCommand implements Callable<Integer> {

	private static final SynthPipeline.Options DEFAULTS = new SynthPipeline.Options();

	@Mixin
	CommonOptions common;

	@Spec
	CommandSpec spec;

	@Option(names = "--out", required = true, paramLabel = "DIR", description = "Output folder.")
	Path out;

	@Option(names = "--tile", paramLabel = "PX", description = "Tile width = height (default: ${DEFAULT-VALUE}).")
	int tile = DEFAULTS.tile;

	@Option(names = "--layout", paramLabel = "CxR",
		description = "Columns x rows; 2x2 is the report's Table 1 scaled to the tile (default: ${DEFAULT-VALUE}).")
	String layout = DEFAULTS.columns + "x" + DEFAULTS.rows;

	@Option(names = "--k", paramLabel = "K", description = "Division-model K in px^-2 (default: 2e-11 (12288/tile)^2).")
	Double k;

	@Option(names = "--center", paramLabel = "X,Y", description = "Distortion centre in tile pixels (default: 0.52,0.48 x tile).")
	String center;

	@Option(names = "--noise", paramLabel = "SIGMA",
		description = "Gaussian noise sd as a fraction of the full grey range (default: ${DEFAULT-VALUE}).")
	double noise = DEFAULTS.noise;

	@Option(names = "--offset-error", paramLabel = "PX",
		description = "Perturb the offsets written to project.xml by up to +-PX per axis (truth keeps the true ones).")
	double offsetError = DEFAULTS.offsetError;

	@Option(names = "--bit-depth", paramLabel = "8|16", description = "Bits per pixel (default: ${DEFAULT-VALUE}).")
	int bitDepth = DEFAULTS.bitDepth;

	@Option(names = "--seed", paramLabel = "N", description = "Seed of specimen, noise and offsets (default: ${DEFAULT-VALUE}).")
	long seed = DEFAULTS.seed;

	@Option(names = "--threads", paramLabel = "N", description = "Rendering threads (default: all cores).")
	Integer threads;

	@Option(names = "--supersample", paramLabel = "N",
		description = "Samples per pixel along each axis (default: ${DEFAULT-VALUE}).")
	int supersample = DEFAULTS.supersampling;

	@Option(names = "--texture", paramLabel = "DIR", description = "Folder of real EM images (PNG/TIFF) used as a detail layer.")
	Path texture;

	@Option(names = "--force", description = "Overwrite an existing project in the output folder.")
	boolean force;

	@Override
	public Integer call() {
		final SynthPipeline.Options o = new SynthPipeline.Options();
		o.out = out;
		o.tile = tile;
		final int[] cr = SynthPipeline.parseLayout(layout);
		o.columns = cr[0];
		o.rows = cr[1];
		o.k = k;
		if (center != null) o.center = SynthPipeline.parsePair(center, "--center");
		o.noise = noise;
		o.offsetError = offsetError;
		o.bitDepth = bitDepth;
		o.seed = seed;
		if (threads != null) o.threads = threads;
		o.supersampling = supersample;
		o.texture = texture;
		o.force = force;
		final SynthPipeline.Result r = SynthPipeline.run(o);
		spec.commandLine().getOut().println("synth: " + r.summary());
		return 0;
	}
}
