package org.overlaplens.fiji;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;

import java.lang.reflect.Field;
import java.lang.reflect.Modifier;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.scijava.Context;
import org.scijava.command.CommandInfo;
import org.scijava.command.CommandModule;
import org.scijava.command.CommandService;
import org.scijava.module.Module;
import org.scijava.module.ModuleService;
import org.scijava.prefs.PrefService;
import org.overlaplens.cli.EstimateCommand;
import org.overlaplens.fit.ModelChoice;
import org.overlaplens.fit.Objective;
import org.overlaplens.fit.Regularizer;
import org.overlaplens.model.TilePlacement;
import org.overlaplens.pipeline.EstimateOptions;
import org.overlaplens.util.Choices;

import picocli.CommandLine;

class EstimateLensDistortionCommandTest {

	private Context context;

	@BeforeEach
	void start() {
		context = new Context();
		// the dialog's remembered values (java.util.prefs, in target/ for tests) would leak from test to test
		context.service(PrefService.class).clear(EstimateLensDistortionCommand.class);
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
		for (final String name : new String[] { "project", "outputDir", "tiles", "layer", "norm", "window",
			"analysisWindow", "offsetTolerance", "model", "objective", "regularizer", "lambda", "tileModel", "degree",
			"folds", "seed", "sweepDx", "sweepDy", "threads" })
			assertNotNull(info.getInput(name), "parameter " + name);
	}

	/** The choices an annotation must spell out are the options model's words, in its order. */
	@Test
	void choicesAreTheEnumsWords() {
		final CommandInfo info = context.service(CommandService.class).getCommand(EstimateLensDistortionCommand.class);
		assertEquals(Choices.labels(ModelChoice.values()), info.getInput("model").getChoices());
		assertEquals(Choices.labels(Objective.values()), info.getInput("objective").getChoices());
		assertEquals(Choices.labels(Regularizer.values()), info.getInput("regularizer").getChoices());
		assertEquals(Choices.labels(TilePlacement.values()), info.getInput("tileModel").getChoices());
	}

	/** A macro or dialog that leaves an option out means what the command line means without it. */
	@Test
	void defaultsGiveTheCommandLinesOptions(@TempDir final Path dir) throws Exception {
		final Path project = dir.resolve("p.xml"), out = dir.resolve("out");
		final CommandInfo info = context.service(CommandService.class).getCommand(EstimateLensDistortionCommand.class);
		final Module module = context.service(ModuleService.class).createModule(info);
		module.setInput("project", project.toFile());
		module.setInput("outputDir", out.toFile());
		final EstimateOptions fiji = ((EstimateLensDistortionCommand) ((CommandModule) module).getCommand()).options();

		final CommandLine cl = new CommandLine(new EstimateCommand());
		cl.parseArgs(project.toString(), "--out", out.toString());
		final EstimateOptions cli = ((EstimateCommand) cl.getCommand()).options();

		assertEquals(cli.toMap(), fiji.toMap());
		assertEquals(cli.threads, fiji.threads);
		assertEquals(cli.project, fiji.project);
		assertEquals(cli.outDir, fiji.outDir);
		// what the map does not show: every field of the fit's and SIFT's options
		for (final Object[] pair : new Object[][] { { cli.fit, fiji.fit }, { cli.sift, fiji.sift } })
			for (final Field f : pair[0].getClass().getFields())
				if (!Modifier.isStatic(f.getModifiers())) assertEquals(f.get(pair[0]), f.get(pair[1]), f.getName());
		assertEquals(new EstimateOptions().toMap(), fiji.toMap(), "and both are the options model's");
	}

	@Test
	void badChoiceNamesTheOptionAsTheCommandLine(@TempDir final Path dir) throws Exception {
		final CommandModule m = context.service(CommandService.class).run(EstimateLensDistortionCommand.class, true,
			"project", dir.resolve("p.xml").toFile(), "outputDir", dir.resolve("out").toFile(), "model", "fisheye",
			"folds", 1).get();
		assertTrue(m.isCanceled(), "refused");
		assertTrue(m.getCancelReason().startsWith("--model 'fisheye': expected one of division, division2"), m
			.getCancelReason());
		context.service(PrefService.class).clear(EstimateLensDistortionCommand.class); // the run remembered fisheye
		final CommandModule f = context.service(CommandService.class).run(EstimateLensDistortionCommand.class, true,
			"project", dir.resolve("p.xml").toFile(), "outputDir", dir.resolve("out").toFile(), "folds", 1).get();
		assertTrue(f.isCanceled(), "refused");
		assertTrue(f.getCancelReason().startsWith("--folds must be 2..100"), f.getCancelReason());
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
