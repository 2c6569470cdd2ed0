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

	@Option(names = "--tile", paramLabel = "PX", description = "Tile width, and height unless --tile-height (default: ${DEFAULT-VALUE}).")
	int tile = DEFAULTS.tile;

	@Option(names = "--tile-height", paramLabel = "PX", description = "Tile height, for non-square tiles (default: --tile).")
	Integer tileHeight;

	@Option(names = "--layout", paramLabel = "CxR",
		description = "Columns x rows; 2x2 is the report's Table 1 scaled to the tile (default: ${DEFAULT-VALUE}).")
	String layout = DEFAULTS.columns + "x" + DEFAULTS.rows;

	@Option(names = "--k", paramLabel = "K", description = "Division-model K in px^-2 (default: 2e-11 (12288/tile)^2).")
	Double k;

	@Option(names = "--center", paramLabel = "X,Y", description = "Distortion centre in tile pixels, at most one tile off the tile (default: 0.52,0.48 x tile).")
	String center;

	@Option(names = "--noise", paramLabel = "SIGMA",
		description = "Gaussian noise sd as a fraction of the full grey range (default: ${DEFAULT-VALUE}).")
	double noise = DEFAULTS.noise;

	@Option(names = "--offset-error", paramLabel = "PX",
		description = "Perturb the offsets written to project.xml by up to +-PX per axis, at most half the tile (truth keeps the true ones).")
	double offsetError = DEFAULTS.offsetError;

	@Option(names = "--bit-depth", paramLabel = "8|16", description = "Bits per pixel (default: ${DEFAULT-VALUE}).")
	int bitDepth = DEFAULTS.bitDepth;

	@Option(names = "--seed", paramLabel = "N", description = "Seed of specimen, noise and offsets (default: ${DEFAULT-VALUE}).")
	long seed = DEFAULTS.seed;

	@Option(names = "--threads", paramLabel = "N", description = "Rendering threads; 0 or absent: all cores.")
	Integer threads;

	@Option(names = "--supersample", paramLabel = "N",
		description = "Samples per pixel along each axis (default: ${DEFAULT-VALUE}).")
	int supersample = DEFAULTS.supersampling;

	@Option(names = "--texture", paramLabel = "DIR", description = "Folder of real EM images (PNG/TIFF) used as a detail layer.")
	Path texture;

	@Option(names = "--distortion", paramLabel = "FILE.json[#N]",
		description = "Render through the N-th (from 0; default 0) real lens calibration in FILE.json (render transform specs " +
			"holding NonLinearCoordinateTransform data) instead of the division model: scaled and centred onto the tile, " +
			"its best-fit affine removed; truth.json's \"distortion\" describes it. Excludes --k and --center.")
	String distortion;

	@Option(names = "--overlap", paramLabel = "F",
		description = "Overlap of grid neighbours as a fraction of the tile (0..0.9): a regular grid, 2x2 too " +
			"(default: 2x2 the report's Table 1, other grids about 0.1).")
	Double overlap;

	@Option(names = "--force", description = "Overwrite an existing project in the output folder.")
	boolean force;

	@Override
	public Integer call() {
		final SynthPipeline.Options o = new SynthPipeline.Options();
		o.out = out;
		o.tile = tile;
		o.tileHeight = tileHeight;
		final int[] cr = SynthPipeline.parseLayout(layout);
		o.columns = cr[0];
		o.rows = cr[1];
		o.k = k;
		if (center != null) o.center = SynthPipeline.parsePair(center, "--center");
		o.noise = noise;
		o.offsetError = offsetError;
		o.bitDepth = bitDepth;
		o.seed = seed;
		o.threads = CommonOptions.threads(threads);
		o.supersampling = supersample;
		o.texture = texture;
		o.force = force;
		o.distortion = distortion;
		o.overlap = overlap;
		// a line per tile written on stderr (at the report's scale a tile takes tens of seconds); stdout keeps the summary
		final SynthPipeline.Result r = SynthPipeline.run(o, org.overlaplens.pipeline.Progress.lines(spec.commandLine()
			.getErr()));
		spec.commandLine().getOut().println("synth: " + r.summary());
		return 0;
	}
}
