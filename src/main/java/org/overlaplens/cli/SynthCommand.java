package org.overlaplens.cli;

import java.util.concurrent.Callable;

import org.overlaplens.OverlapLensException;

import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;

@Command(name = "synth", mixinStandardHelpOptions = true,
	description = "Writes a synthetic montage with known distortion and offsets (tiles, TrakEM2 project, truth.json).")
public final class SynthCommand implements Callable<Integer> {

	@Mixin
	CommonOptions common;

	@Override
	public Integer call() {
		throw new OverlapLensException("'synth' is not yet available in this build");
	}
}
