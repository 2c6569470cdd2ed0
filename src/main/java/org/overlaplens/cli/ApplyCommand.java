package org.overlaplens.cli;

import java.util.concurrent.Callable;

import org.overlaplens.OverlapLensException;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;

@Command(name = "apply", mixinStandardHelpOptions = true,
	description = "Writes the lens correction of a result.json into every patch of a TrakEM2 project.")
public final class ApplyCommand implements Callable<Integer> {

	@Mixin
	CommonOptions common;

	@Override
	public Integer call() {
		throw new OverlapLensException("'apply' is not yet available in this build");
	}
}
