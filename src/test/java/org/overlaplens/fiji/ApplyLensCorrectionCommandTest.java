package org.overlaplens.fiji;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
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
import org.overlaplens.trakem2.TrakEM2Patch;
import org.overlaplens.trakem2.TrakEM2ProjectCreator;
import org.overlaplens.trakem2.TrakEM2ProjectReader;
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
		TrakEM2ProjectCreator.write(project, "p", Arrays.asList(new TrakEM2ProjectCreator.NewPatch("a", "a.tif", 512,
			512, 0, 0, 255, 0, 0), new TrakEM2ProjectCreator.NewPatch("b", "b.tif", 512, 512, 0, 0, 255, 460, 3)));
		final byte[] before = Files.readAllBytes(project);
		final Path result = dir.resolve("result.json");
		Files.write(result, ("{\"model\": {\"type\": \"division\", \"K\": 5e-8, \"center\": [260, 250], " +
			"\"tile_size\": [512, 512]}}").getBytes(StandardCharsets.UTF_8));
		final Path out = dir.resolve("corrected.xml");
		final CommandModule m = context.service(CommandService.class).run(ApplyLensCorrectionCommand.class, true,
			"project", project.toFile(), "model", result.toFile(), "output", out.toFile()).get();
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
		TrakEM2ProjectCreator.write(project, "p", Arrays.asList(new TrakEM2ProjectCreator.NewPatch("a", "a.tif", 64,
			64, 0, 0, 255, 0, 0)));
		final CommandModule m = context.service(CommandService.class).run(ApplyLensCorrectionCommand.class, true,
			"project", project.toFile(), "model", dir.resolve("nope.json").toFile(), "output", dir.resolve("o.xml")
				.toFile()).get();
		assertTrue(m.isCanceled());
		assertTrue(m.getCancelReason().contains("nope.json"), m.getCancelReason());
		assertFalse(Files.exists(dir.resolve("o.xml")));
	}
}
