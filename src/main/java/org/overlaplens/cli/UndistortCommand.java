package org.overlaplens.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.concurrent.Callable;

import org.overlaplens.pipeline.Progress;
import org.overlaplens.pipeline.UndistortPipeline;
import org.overlaplens.resample.StripResampler;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

@Command(name = "undistort", mixinStandardHelpOptions = true,
	description = { "Writes lens-corrected tile images (for BigStitcher, Fiji's Grid/Collection stitching and other " +
		"plain-image tools) and a copy of the project or render specs pointing at them.",
		"Each tile of the model's size becomes DIR/<name>.tif: same bit depth, inverse mapping through the correction " +
			"without its affine part (the pixel size is kept), on a canvas a few px larger or smaller than the raw tile " +
			"that holds every raw pixel, read and written strip by strip; corners with no raw pixel are 0. The project " +
			"(or specs) is written to DIR under its own name, each patch with the canvas's size and origin (the content " +
			"stays where it was), with render tiles' lens corrections removed from their transforms. Inputs are never " +
			"overwritten: a DIR that holds them under the output names is refused; other existing files of those names " +
			"only with --force." })
public final class UndistortCommand implements Callable<Integer> {

	@Mixin
	CommonOptions common;

	@Spec
	CommandSpec spec;

	@Parameters(index = "0", paramLabel = "PROJECT-or-SPECS",
		description = "A TrakEM2 project (.xml, .xml.gz) or render tile specs (.json); not modified.")
	Path input;

	@Option(names = "--model", required = true, paramLabel = "RESULT.json", description = "result.json of estimate or fit (its \"model\").")
	Path model;

	@Option(names = "--out", required = true, paramLabel = "DIR", description = "Folder for the corrected tiles and the project or specs.")
	Path out;

	@Option(names = "--interpolation", defaultValue = "bicubic", paramLabel = "bilinear|bicubic",
		description = "Resampling of the raw tile (default: ${DEFAULT-VALUE}).")
	String interpolation;

	@Option(names = "--threads", paramLabel = "N", description = "Threads; 0 or absent: all cores. The output is the same for any.")
	Integer threads;

	@Option(names = "--force", description = "Replace corrected tiles or the project/specs that exist already in DIR (never an input).")
	boolean force;

	@Option(names = "--allow-differing-layers", description = "RESULT.json is a pooled result whose \"layers_differing\" " +
		"names layers of the input: put the pooled model on them anyway (refused otherwise; use the layer's own " +
		"layer-Z/result.json).")
	boolean allowDifferingLayers;

	@Override
	public Integer call() {
		final StripResampler.Interpolation ip;
		switch (interpolation.toLowerCase(java.util.Locale.ROOT)) {
			case "bilinear": ip = StripResampler.Interpolation.BILINEAR; break;
			case "bicubic": ip = StripResampler.Interpolation.BICUBIC; break;
			default: throw org.overlaplens.OverlapLensException.badOption("--interpolation must be bilinear or bicubic, is '" +
				interpolation + "'");
		}
		final PrintWriter log = spec.commandLine().getOut();
		UndistortPipeline.run(input, model, out, ip, CommonOptions.threads(threads), force,
			allowDifferingLayers, Progress.lines(log));
		return 0;
	}
}
