package org.overlaplens.cli;

import java.util.concurrent.Callable;

import org.overlaplens.OverlapLensException;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;

@Command(name = "demo", mixinStandardHelpOptions = true,
	description = "Makes a small synthetic montage and runs estimate on it.")
public final class DemoCommand implements Callable<Integer> {

	@Mixin
	CommonOptions common;

	@Override
	public Integer call() {
		throw new OverlapLensException("'demo' is not yet available in this build");
	}
}
