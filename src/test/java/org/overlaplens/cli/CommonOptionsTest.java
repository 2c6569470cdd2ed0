package org.overlaplens.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.overlaplens.OverlapLensException;

import picocli.CommandLine;

class CommonOptionsTest {

	static final int CORES = Runtime.getRuntime().availableProcessors();

	/**
	 * issue 17: --threads 0 or absent means all cores on the command line, as it does in the Fiji command; a negative
	 * count is refused naming the option. Every command takes it from the options model (EstimateOptionSpecs.threads).
	 */
	@Test
	void threadsZeroOrAbsentMeansAllCores() {
		assertEquals(CORES, undistort("p.xml", "--model", "r.json", "--out", "o").threads);
		assertEquals(CORES, undistort("p.xml", "--model", "r.json", "--out", "o", "--threads", "0").threads);
		assertEquals(3, undistort("p.xml", "--model", "r.json", "--out", "o", "--threads", "3").threads);
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> undistort("p.xml", "--model",
			"r.json", "--out", "o", "--threads", "-2"));
		assertEquals(OverlapLensException.Kind.BAD_OPTION, e.kind());
		assertTrue(e.getMessage().startsWith("--threads "), e.getMessage());
		for (final String[] args : new String[][] { { "synth", "--out", "m" }, { "features", "i.tif", "--out", "f.csv" },
			{ "demo" } })
		{
			final CommandLine cl = new CommandLine(new Main());
			final String[] with = java.util.Arrays.copyOf(args, args.length + 2);
			with[args.length] = "--threads";
			with[args.length + 1] = "0";
			@SuppressWarnings({ "unchecked", "rawtypes" })
			final ModelOptions.Given g = ((ModelOptions.Source) cl.parseArgs(with).subcommand().commandSpec()
				.userObject()).given();
			@SuppressWarnings("unchecked")
			final Object o = g.into(newOptions(args[0]));
			assertEquals(CORES, threadsOf(o), args[0]);
		}
	}

	private static org.overlaplens.pipeline.UndistortPipeline.Options undistort(final String... args) {
		final UndistortCommand c = new UndistortCommand();
		new CommandLine(c).parseArgs(args);
		return c.given.into(new org.overlaplens.pipeline.UndistortPipeline.Options());
	}

	private static Object newOptions(final String command) {
		switch (command) {
			case "synth": return new org.overlaplens.pipeline.SynthPipeline.Options();
			case "features": return new org.overlaplens.pipeline.FeaturesPipeline.Options();
			default: return new org.overlaplens.pipeline.DemoPipeline.Options();
		}
	}

	private static int threadsOf(final Object o) {
		if (o instanceof org.overlaplens.pipeline.SynthPipeline.Options) return ((org.overlaplens.pipeline.SynthPipeline
			.Options) o).threads;
		if (o instanceof org.overlaplens.pipeline.FeaturesPipeline.Options) return ((org.overlaplens.pipeline
			.FeaturesPipeline.Options) o).threads;
		return ((org.overlaplens.pipeline.DemoPipeline.Options) o).threads;
	}

	/** estimate's options as the pipeline gets them: --threads 0 passes validation with every core. */
	@Test
	void estimateTakesThreadsZero() {
		final EstimateCommand c = new EstimateCommand();
		new CommandLine(c).parseArgs("p.xml", "--out", "o", "--threads", "0");
		assertEquals(CORES, c.options().threads);
		new CommandLine(c).parseArgs("p.xml", "--out", "o", "--threads", "2");
		assertEquals(2, c.options().threads);
	}
}
