package org.overlaplens.cli;

import java.util.concurrent.Callable;

import org.overlaplens.pipeline.FeaturesOptionSpecs;
import org.overlaplens.pipeline.FeaturesPipeline;
import org.overlaplens.pipeline.Progress;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Spec;

@Command(name = "features", mixinStandardHelpOptions = true, modelTransformer = ModelOptions.class,
	description = "Extracts SIFT features from one image (optionally inside a rectangle) into a CSV file " +
		"(header x,y,scale,orientation,d0..d127; coordinates in the image's pixels, descriptors in OpenCV units).")
public final class FeaturesCommand implements Callable<Integer>, ModelOptions.Source {

	@Mixin
	CommonOptions common;

	@Spec
	CommandSpec spec;

	/** Every option of features: made from the options model, {@link FeaturesOptionSpecs#SET}. */
	final ModelOptions.Given<FeaturesPipeline.Options> given = new ModelOptions.Given<>(FeaturesOptionSpecs.SET);

	@Override
	public ModelOptions.Given<?> given() {
		return given;
	}

	@Override
	public Integer call() {
		final FeaturesPipeline.Options o = given.into(new FeaturesPipeline.Options());
		final int count = FeaturesPipeline.run(o, Progress.NONE);
		spec.commandLine().getOut().println(count + " features -> " + o.out);
		return 0;
	}
}
