package org.overlaplens.fiji;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.pipeline.SynthOptionSpecs;
import org.overlaplens.pipeline.SynthPipeline;
import org.overlaplens.synth.MontageTruth;
import org.overlaplens.trakem2.TrakEM2ProjectReader;
import org.scijava.Context;
import org.scijava.command.CommandModule;
import org.scijava.command.CommandService;

class SynthesizeMontageCommandTest {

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
	void writesAMontageWithTruthThroughTheCommandService(@TempDir final Path dir) throws Exception {
		final CommandModule m = context.service(CommandService.class).run(SynthesizeMontageCommand.class, true, "out",
			dir.toFile(), "tile", 256, "layout", "2x1", "k", "1e-7", "seed", 7L, "distortion", "", "overlap", "", "tileHeight", 0).get();
		assertFalse(m.isCanceled(), String.valueOf(m.getCancelReason()));
		final MontageTruth t = org.overlaplens.io.TruthFile.read(dir.resolve("truth.json"));
		assertEquals(1e-7, t.k);
		assertEquals(2, t.tiles().size());
		assertEquals(2, TrakEM2ProjectReader.read(dir.resolve("project.xml")).patches().size());
		for (final MontageTruth.TileTruth tile : t.tiles()) assertTrue(Files.isRegularFile(dir.resolve(tile.file)));
	}

	/**
	 * Each parameter is an option of synth's option set, with its label and tooltip (the CLI's --threads,
	 * --supersample and --texture are not in the dialog); the defaults are the command line's.
	 */
	@Test
	void parametersAreTheOptionsModels() throws Exception {
		final org.scijava.command.CommandInfo info = context.service(CommandService.class).getCommand(
			SynthesizeMontageCommand.class);
		assertNotNull(info, "discovered through the annotation index");
		ModelParametersTest.assertParametersAreTheModels(SynthesizeMontageCommand.class, SynthOptionSpecs.SET, "--threads");
		context.service(org.scijava.prefs.PrefService.class).clear(SynthesizeMontageCommand.class);
		final org.scijava.module.Module module = context.service(org.scijava.module.ModuleService.class).createModule(
			info);
		final SynthPipeline.Options fiji = ((SynthesizeMontageCommand) ((CommandModule) module).getCommand()).options(),
			cli = SynthOptionSpecs.SET.defaults();
		for (final org.overlaplens.util.OptionSpec<SynthPipeline.Options> s : SynthOptionSpecs.SET.specs())
			assertEquals(s.get(cli), s.get(fiji), s.name());
	}

	@Test
	void badLayoutCancelsWithOneLine(@TempDir final Path dir) throws Exception {
		final CommandModule m = context.service(CommandService.class).run(SynthesizeMontageCommand.class, true, "out",
			dir.toFile(), "layout", "two by two").get();
		assertTrue(m.isCanceled());
		assertTrue(m.getCancelReason().contains("layout"), m.getCancelReason());
		assertFalse(Files.exists(dir.resolve("project.xml")));
	}

	/** (SciJava persists parameters between runs: each test passes the ones the other sets.) */
	@Test
	void takesTheCalibrationFieldTileHeightAndOverlapOfTheCommandLine(@TempDir final Path dir) throws Exception {
		final double[][] beta = { { 1, 0 }, { 0, 1 }, { 2e-4, 0 }, { 0, 0 }, { 0, 2e-4 }, { 0, 0 } };
		final String data = new org.overlaplens.trakem2.NonLinearTransform(2, beta, new double[6],
			new double[] { 1, 1, 1, 1, 1, 0 }, 512, 384).format();
		final Path cal = dir.resolve("cal.json");
		Files.write(cal, ("[{\"className\": \"lenscorrection.NonLinearTransform\", \"dataString\": \"" + data + "\"}]")
			.getBytes(java.nio.charset.StandardCharsets.UTF_8));
		final Path out = dir.resolve("out");
		final CommandModule m = context.service(CommandService.class).run(SynthesizeMontageCommand.class, true, "out",
			out.toFile(), "tile", 256, "tileHeight", 192, "layout", "2x1", "overlap", "0.5", "distortion", cal + "#0", "k", "", "center", "").get();
		assertFalse(m.isCanceled(), String.valueOf(m.getCancelReason()));
		final MontageTruth t = org.overlaplens.io.TruthFile.read(out.resolve("truth.json"));
		assertEquals(192, t.tileHeight);
		assertEquals(128, t.tiles().get(1).x, 0.008 * 256 + 0.05);
		assertEquals(0, ((Number) t.distortion().get("index")).intValue());
		assertEquals(2.0, ((Number) t.distortion().get("scale")).doubleValue());
	}
}
