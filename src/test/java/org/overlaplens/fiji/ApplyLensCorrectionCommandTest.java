package org.overlaplens.fiji;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.pipeline.ApplyOptionSpecs;
import org.overlaplens.pipeline.ApplyPipeline;
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2ProjectCreator;
import org.overlaplens.trakem2.TrakEM2ProjectReader;
import org.overlaplens.util.AtomicFiles;
import org.scijava.Context;
import org.scijava.command.CommandModule;
import org.scijava.command.CommandService;

class ApplyLensCorrectionCommandTest {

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
	void correctsEveryPatchOfTheTileSizeThroughTheCommandService(@TempDir final Path dir) throws Exception {
		final Path project = dir.resolve("p.xml");
		AtomicFiles.write(project, TrakEM2ProjectCreator.encode("p", Arrays.asList(new TrakEM2ProjectCreator.NewPatch("a", "a.tif", 512,
			512, 0, 0, 255, 0, 0), new TrakEM2ProjectCreator.NewPatch("b", "b.tif", 512, 512, 0, 0, 255, 460, 3))));
		final byte[] before = Files.readAllBytes(project);
		final Path result = dir.resolve("result.json");
		Files.write(result, ("{\"model\": {\"type\": \"division\", \"K\": 5e-8, \"center\": [260, 250], " +
			"\"tile_size\": [512, 512]}}").getBytes(StandardCharsets.UTF_8));
		final Path out = dir.resolve("corrected.xml");
		final CommandModule m = context.service(CommandService.class).run(ApplyLensCorrectionCommand.class, true,
			"project", project.toFile(), "model", result.toFile(), "out", out.toFile()).get();
		assertFalse(m.isCanceled(), String.valueOf(m.getCancelReason()));
		assertArrayEquals(before, Files.readAllBytes(project), "input untouched");
		for (final TrakEM2Patch p : TrakEM2ProjectReader.read(out).patches()) {
			assertTrue(p.hasCoordinateTransform(), "patch " + p.oid + " corrected");
			assertNotNull(p.transforms.get(0).data);
		}
	}

	@Test
	void missingModelCancelsWithTheFileName(@TempDir final Path dir) throws Exception {
		final Path project = dir.resolve("p.xml");
		AtomicFiles.write(project, TrakEM2ProjectCreator.encode("p", Arrays.asList(new TrakEM2ProjectCreator.NewPatch("a", "a.tif", 64,
			64, 0, 0, 255, 0, 0))));
		final CommandModule m = context.service(CommandService.class).run(ApplyLensCorrectionCommand.class, true,
			"project", project.toFile(), "model", dir.resolve("nope.json").toFile(), "out", dir.resolve("o.xml")
				.toFile()).get();
		assertTrue(m.isCanceled());
		assertTrue(m.getCancelReason().contains("nope.json"), m.getCancelReason());
		assertFalse(Files.exists(dir.resolve("o.xml")));
	}

	/** The command line's guards: an existing lens correction is refused unless replace or append; nothing overwritten. */
	@Test
	void refusesAnExistingLensCorrectionUnlessReplaceOrAppendAndNeverOverwrites(@TempDir final Path dir)
		throws Exception
	{
		final Path project = dir.resolve("p.xml");
		AtomicFiles.write(project, TrakEM2ProjectCreator.encode("p", Arrays.asList(new TrakEM2ProjectCreator.NewPatch("a", "a.tif", 512,
			512, 0, 0, 255, 0, 0), new TrakEM2ProjectCreator.NewPatch("b", "b.tif", 512, 512, 0, 0, 255, 460, 3))));
		final Path result = dir.resolve("result.json");
		Files.write(result, ("{\"model\": {\"type\": \"division\", \"K\": 5e-8, \"center\": [260, 250], " +
			"\"tile_size\": [512, 512]}}").getBytes(StandardCharsets.UTF_8));
		final Path once = dir.resolve("once.xml");
		assertFalse(run(project, result, once).isCanceled());

		// a second correction on top of the first: refused, naming the patch and the parameters to choose
		final CommandModule twice = run(once, result, dir.resolve("twice.xml"));
		assertTrue(twice.isCanceled());
		assertTrue(twice.getCancelReason().contains("replace") && twice.getCancelReason().contains("append") && !twice
			.getCancelReason().contains("--"), twice.getCancelReason());
		assertFalse(Files.exists(dir.resolve("twice.xml")));

		final CommandModule replaced = run(once, result, dir.resolve("replaced.xml"), "replace", true);
		assertFalse(replaced.isCanceled(), String.valueOf(replaced.getCancelReason()));
		for (final TrakEM2Patch p : TrakEM2ProjectReader.read(dir.resolve("replaced.xml")).patches())
			assertEquals(1, leaves(p.transforms), "patch " + p.oid + ": one lens correction");
		final CommandModule appended = run(once, result, dir.resolve("appended.xml"), "append", true);
		assertFalse(appended.isCanceled(), String.valueOf(appended.getCancelReason()));
		for (final TrakEM2Patch p : TrakEM2ProjectReader.read(dir.resolve("appended.xml")).patches())
			assertEquals(2, leaves(p.transforms), "patch " + p.oid + ": the old and the new correction");

		// an existing output is never replaced from Fiji
		final byte[] before = Files.readAllBytes(dir.resolve("replaced.xml"));
		final CommandModule again = run(once, result, dir.resolve("replaced.xml"), "replace", true);
		assertTrue(again.isCanceled());
		assertTrue(again.getCancelReason().contains("exists already") && !again.getCancelReason().contains("--force"),
			again.getCancelReason());
		assertArrayEquals(before, Files.readAllBytes(dir.resolve("replaced.xml")));
	}

	/** Each parameter is an option of apply's option set, with its label and tooltip; the defaults are the command line's. */
	@Test
	void parametersAreTheOptionsModels() throws Exception {
		final org.scijava.command.CommandInfo info = context.service(CommandService.class).getCommand(
			ApplyLensCorrectionCommand.class);
		assertNotNull(info, "discovered through the annotation index");
		ModelParametersTest.assertParametersAreTheModels(ApplyLensCorrectionCommand.class, ApplyOptionSpecs.SET);
		context.service(org.scijava.prefs.PrefService.class).clear(ApplyLensCorrectionCommand.class);
		final org.scijava.module.Module module = context.service(org.scijava.module.ModuleService.class).createModule(
			info);
		final ApplyPipeline.Options fiji = ((ApplyLensCorrectionCommand) ((CommandModule) module).getCommand())
			.options(), cli = ApplyOptionSpecs.SET.defaults();
		for (final org.overlaplens.util.OptionSpec<ApplyPipeline.Options> s : ApplyOptionSpecs.SET.specs())
			assertEquals(s.get(cli), s.get(fiji), s.name());
	}

	@Test
	void projectModelAndOutputAreNotRemembered() {
		final org.scijava.command.CommandInfo info = context.service(CommandService.class).getCommand(
			ApplyLensCorrectionCommand.class);
		for (final String name : new String[] { "project", "model", "out" })
			assertFalse(info.getInput(name).isPersisted(), name);
	}

	private CommandModule run(final Path project, final Path result, final Path out, final Object... more)
		throws Exception
	{
		final Object[] inputs = new Object[10 + more.length];
		final Object[] base = { "project", project.toFile(), "model", result.toFile(), "out", out.toFile(), "replace",
			false, "append", false };
		System.arraycopy(base, 0, inputs, 0, base.length);
		System.arraycopy(more, 0, inputs, base.length, more.length);
		return context.service(CommandService.class).run(ApplyLensCorrectionCommand.class, true, inputs).get();
	}

	private static int leaves(final java.util.List<org.overlaplens.trakem2.CoordinateTransformSpec> transforms) {
		int n = 0;
		for (final org.overlaplens.trakem2.CoordinateTransformSpec t : transforms)
			n += t.children.isEmpty() ? 1 : leaves(t.children);
		return n;
	}
}
