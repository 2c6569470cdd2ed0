package org.overlaplens.cli;

import java.util.concurrent.Callable;

import org.overlaplens.OverlapLensException;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;

@Command(name = "features", mixinStandardHelpOptions = true,
	description = "Extracts SIFT features from one image (optionally inside a rectangle) into a CSV file.")
public final class FeaturesCommand implements Callable<Integer> {

	@Mixin
	CommonOptions common;

	@Override
	public Integer call() {
		throw new OverlapLensException("'features' is not yet available in this build");
	}
}
