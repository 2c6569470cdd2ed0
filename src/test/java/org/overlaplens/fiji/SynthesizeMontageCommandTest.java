package org.overlaplens.fiji;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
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
			dir.toFile(), "tile", 256, "layout", "2x1", "k", "1e-7", "seed", 7L).get();
		assertFalse(m.isCanceled(), String.valueOf(m.getCancelReason()));
		final MontageTruth t = org.overlaplens.io.TruthFile.read(dir.resolve("truth.json"));
		assertEquals(1e-7, t.k);
		assertEquals(2, t.tiles().size());
		assertEquals(2, TrakEM2ProjectReader.read(dir.resolve("project.xml")).patches().size());
		for (final MontageTruth.TileTruth tile : t.tiles()) assertTrue(Files.isRegularFile(dir.resolve(tile.file)));
	}

	@Test
	void badLayoutCancelsWithOneLine(@TempDir final Path dir) throws Exception {
		final CommandModule m = context.service(CommandService.class).run(SynthesizeMontageCommand.class, true, "out",
			dir.toFile(), "layout", "two by two").get();
		assertTrue(m.isCanceled());
		assertTrue(m.getCancelReason().contains("layout"), m.getCancelReason());
		assertFalse(Files.exists(dir.resolve("project.xml")));
	}
}
