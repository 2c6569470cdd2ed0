package org.overlaplens.cli;

import java.util.concurrent.Callable;

import org.overlaplens.OverlapLensException;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;

@Command(name = "fit", mixinStandardHelpOptions = true,
	description = "Fits a distortion model to correspondences measured by other tools (matches.csv).")
public final class FitCommand implements Callable<Integer> {

	@Mixin
	CommonOptions common;

	@Override
	public Integer call() {
		throw new OverlapLensException("'fit' is not yet available in this build");
	}
}
