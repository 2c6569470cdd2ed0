package org.overlaplens.pipeline;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.overlaplens.OverlapLensException;

class OutputFolderTest {

	@TempDir
	Path dir;

	static final List<String> NAMES = Arrays.asList("result.json", "sweep.csv");

	private void run(final String result, final boolean sweep) {
		final OutputFolder f = OutputFolder.open(dir, "fit", NAMES);
		f.removeEarlierOutputs();
		f.writeString("result.json", result);
		if (sweep) f.writeString("sweep.csv", "dx,dy\n");
		f.record();
	}

	private static String read(final Path p) throws Exception {
		return new String(Files.readAllBytes(p), StandardCharsets.UTF_8);
	}

	@Test
	void replacesAndDeletesOnlyWhatTheManifestVouchesFor() throws Exception {
		run("{1}", true);
		run("{2}", false);
		assertEquals("{2}", read(dir.resolve("result.json")));
		assertFalse(Files.exists(dir.resolve("sweep.csv")), "an earlier run's sweep does not survive a run without one");
		// edited since: refused, unchanged
		Files.write(dir.resolve("result.json"), "{mine}".getBytes(StandardCharsets.UTF_8));
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> run("{3}", false));
		assertTrue(e.getMessage().contains("result.json") && e.getMessage().contains("has changed"), e.getMessage());
		assertEquals("{mine}", read(dir.resolve("result.json")));
	}

	@Test
	void aFileNotInTheManifestIsRefusedAndNothingIsCreated() throws Exception {
		final Path sub = dir.resolve("new");
		Files.write(dir.resolve("file.txt"), new byte[] { 1 });
		assertThrows(OverlapLensException.class, () -> OutputFolder.open(dir.resolve("file.txt"), "fit", NAMES));
		Files.createDirectories(sub);
		Files.write(sub.resolve("sweep.csv"), "mine".getBytes(StandardCharsets.UTF_8));
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> OutputFolder.open(sub, "estimate",
			NAMES));
		assertTrue(e.getMessage().contains("sweep.csv") && e.getMessage().contains("not written by an earlier estimate"));
		final String[] left = sub.toFile().list();
		assertEquals(1, left.length);
		// open() alone creates nothing
		OutputFolder.open(dir.resolve("absent"), "fit", NAMES);
		assertFalse(Files.exists(dir.resolve("absent")));
	}

	@Test
	void aGarbledManifestVouchesForNothing() throws Exception {
		run("{1}", false);
		Files.write(dir.resolve(OutputFolder.MANIFEST), "{not json".getBytes(StandardCharsets.UTF_8));
		assertThrows(OverlapLensException.class, () -> OutputFolder.open(dir, "fit", NAMES));
	}

	@Test
	void createdFoldersGoWhenEmpty() throws Exception {
		OutputFolder f = OutputFolder.open(dir, "estimate", NAMES);
		f.removeEarlierOutputs();
		Files.createDirectories(dir.resolve("trakem2.1/trakem2.mipmaps"));
		Files.createDirectories(dir.resolve("trakem2.2/trakem2.mipmaps"));
		Files.write(dir.resolve("trakem2.2/trakem2.mipmaps/tile.jpg"), new byte[] { 1 });
		f.createdFolder("trakem2.1/trakem2.mipmaps/");
		f.createdFolder("trakem2.2/trakem2.mipmaps/");
		f.record();
		f = OutputFolder.open(dir, "estimate", NAMES);
		f.removeEarlierOutputs();
		assertFalse(Files.exists(dir.resolve("trakem2.1")), "empty: removed");
		assertTrue(Files.exists(dir.resolve("trakem2.2/trakem2.mipmaps/tile.jpg")), "TrakEM2 filled it: kept");
	}
}
