package org.overlaplens.cli;

import java.util.concurrent.Callable;

import org.overlaplens.pipeline.Progress;
import org.overlaplens.pipeline.UndistortOptionSpecs;
import org.overlaplens.pipeline.UndistortPipeline;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Spec;

@Command(name = "undistort", mixinStandardHelpOptions = true, modelTransformer = ModelOptions.class,
	description = { "Writes lens-corrected tile images (for BigStitcher, Fiji's Grid/Collection stitching and other " +
		"plain-image tools) and a copy of the project or render specs pointing at them.",
		"Each tile of the model's size becomes DIR/<name>.tif: same bit depth, inverse mapping through the correction " +
			"without its affine part (the pixel size is kept), on a canvas a few px larger or smaller than the raw tile " +
			"that holds every raw pixel, read and written strip by strip; corners with no raw pixel are 0. The project " +
			"(or specs) is written to DIR under its own name, each patch with the canvas's size and origin (the content " +
			"stays where it was), with render tiles' lens corrections removed from their transforms. Inputs are never " +
			"overwritten: a DIR that holds them under the output names is refused; other existing files of those names " +
			"only with --force." })
public final class UndistortCommand implements Callable<Integer>, ModelOptions.Source {

	@Mixin
	CommonOptions common;

	@Spec
	CommandSpec spec;

	/** Every option of undistort: made from the options model, {@link UndistortOptionSpecs#SET}. */
	final ModelOptions.Given<UndistortPipeline.Options> given = new ModelOptions.Given<>(UndistortOptionSpecs.SET);

	@Override
	public ModelOptions.Given<?> given() {
		return given;
	}

	@Override
	public Integer call() {
		UndistortPipeline.run(given.into(new UndistortPipeline.Options()), Progress.lines(spec.commandLine().getOut()));
		return 0;
	}
}
