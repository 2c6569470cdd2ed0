package org.overlaplens.cli;

import java.util.concurrent.Callable;

import org.overlaplens.OverlapLensException;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;

@Command(name = "estimate", mixinStandardHelpOptions = true,
	description = "Estimates the lens distortion from the overlaps of a TrakEM2 project and writes the corrected project and a report.")
public final class EstimateCommand implements Callable<Integer> {

	@Mixin
	CommonOptions common;

	@Override
	public Integer call() {
		throw new OverlapLensException("'estimate' is not yet available in this build");
	}
}
