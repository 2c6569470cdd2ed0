package org.overlaplens.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;
import org.overlaplens.OverlapLensException;

import picocli.CommandLine;

class CommonOptionsTest {

	static final int CORES = Runtime.getRuntime().availableProcessors();

	/** issue 17: --threads 0 means all cores on the command line, as it does in the Fiji command. */
	@Test
	void threadsZeroOrAbsentMeansAllCores() {
		assertEquals(CORES, CommonOptions.threads(null));
		assertEquals(CORES, CommonOptions.threads(0));
		assertEquals(3, CommonOptions.threads(3));
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> CommonOptions.threads(-2));
		assertEquals(OverlapLensException.Kind.BAD_OPTION, e.kind());
		assertTrue(e.getMessage().startsWith("--threads "), e.getMessage());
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
