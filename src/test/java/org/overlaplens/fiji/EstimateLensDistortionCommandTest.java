package org.overlaplens.fiji;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.scijava.Context;
import org.scijava.command.CommandInfo;
import org.scijava.command.CommandModule;
import org.scijava.command.CommandService;

class EstimateLensDistortionCommandTest {

	private Context context;

	@BeforeEach
	void start() {
		context = new Context();
	}

	@AfterEach
	void stop() {
		context.dispose();
	}

	@Test
	void isInTheMenuWithTheCliOptionNames() {
		final CommandInfo info = context.service(CommandService.class).getCommand(EstimateLensDistortionCommand.class);
		assertNotNull(info, "discovered through the annotation index");
		assertEquals("Plugins>Transform>Overlap Lens>Estimate Lens Distortion...", info.getMenuPath().getMenuString()
			.replace(" > ", ">"));
		for (final String name : new String[] { "project", "outputDir", "tiles", "layer", "norm", "window", "model",
			"objective", "regularizer", "lambda", "tileModel", "sweepDx", "sweepDy", "threads" })
			assertNotNull(info.getInput(name), "parameter " + name);
	}

	@Test
	void estimatesASyntheticMontageHeadless(@TempDir final Path dir) throws Exception {
		final org.overlaplens.pipeline.SynthPipeline.Options s = new org.overlaplens.pipeline.SynthPipeline.Options();
		s.out = dir.resolve("montage");
		s.offsetError = 3;
		final org.overlaplens.pipeline.SynthPipeline.Result montage = org.overlaplens.pipeline.SynthPipeline.run(s);
		final File out = dir.resolve("lens").toFile();
		final CommandModule m = context.service(CommandService.class).run(EstimateLensDistortionCommand.class, true,
			"project", montage.project.toFile(), "outputDir", out, "tiles", "0,1,2,3", "threads", 1).get();
		assertTrue(!m.isCanceled(), String.valueOf(m.getCancelReason()));
		for (final String f : new String[] { "result.json", "corrected.xml", "report.html" })
			assertTrue(new File(out, f).isFile(), f);
		final String json = new String(Files.readAllBytes(new File(out, "result.json").toPath()), "UTF-8");
		assertTrue(json.contains("\"type\": \"division\""), "the CLI's defaults: " + json.substring(0, 200));
	}

	@Test
	void badProjectCancelsWithOneLineNamingTheFile(@TempDir final Path dir) throws Exception {
		final Path bad = dir.resolve("broken.xml");
		Files.write(bad, "<not a trakem2 project".getBytes("ISO-8859-1"));
		final File out = dir.resolve("out").toFile();
		final CommandModule m = context.service(CommandService.class).run(EstimateLensDistortionCommand.class, true,
			"project", bad.toFile(), "outputDir", out).get();
		assertTrue(m.isCanceled(), "refused");
		assertTrue(m.getCancelReason().contains("broken.xml"), m.getCancelReason());
		assertTrue(!m.getCancelReason().contains("\n"), "one line");
		assertTrue(!new File(out, "result.json").exists());
	}
}
