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

	@Test
	void aFailedRunLeavesOnlyErrorTxtAndTheFilesItMayKeep() throws Exception {
		final List<String> names = Arrays.asList("result.json", "sweep.csv", "corrected.xml", "error.txt");
		final OutputFolder f = OutputFolder.open(dir, "estimate", names);
		f.removeEarlierOutputs();
		f.writeString("result.json", "{}");
		f.writeString("sweep.csv", "dx,dy\n");
		final Path pending = f.temporary("corrected.xml");
		Files.write(pending, new byte[] { 1 });
		final Path made = dir.resolve("trakem2.1/trakem2.mipmaps");
		Files.createDirectories(made);
		f.createdFolder("trakem2.1/trakem2.mipmaps/", Arrays.asList(dir.resolve("trakem2.1"), made));
		f.failed("estimate failed: no matches", "result.json", "corrected.xml");
		assertFalse(Files.exists(dir.resolve("result.json")));
		assertTrue(Files.exists(dir.resolve("sweep.csv")), "not asked to go");
		assertFalse(Files.exists(pending), "the temporary corrected.xml");
		assertFalse(Files.exists(dir.resolve("trakem2.1")), "the folders it made");
		assertEquals("estimate failed: no matches\n", read(dir.resolve("error.txt")));
		// the manifest vouches for what is left, so the next run may replace it
		OutputFolder.open(dir, "estimate", names).removeEarlierOutputs();
		assertFalse(Files.exists(dir.resolve("error.txt")));
		assertFalse(Files.exists(dir.resolve("sweep.csv")));
	}

	@Test
	void aTemporaryMovedIntoPlaceIsAnOutputOfThisRun() throws Exception {
		final OutputFolder f = OutputFolder.open(dir, "fit", NAMES);
		f.prepare();
		final Path t = f.temporary("result.json");
		Files.write(t, "{3}".getBytes(StandardCharsets.UTF_8));
		f.moveIntoPlace(t, "result.json");
		f.record();
		assertEquals("{3}", read(dir.resolve("result.json")));
		assertFalse(Files.exists(t));
		run("{4}", false);
		assertEquals("{4}", read(dir.resolve("result.json")), "vouched for: replaced");
	}

	@Test
	void anInputThatIsAnOutputIsRefusedBeforeTheFolderIsOpened() throws Exception {
		final Path project = dir.resolve("result.json");
		Files.write(project, new byte[] { 1 });
		final OverlapLensException e = assertThrows(OverlapLensException.class, () -> OutputFolder.refuseBeingAnOutput(
			project, dir, "estimate", NAMES));
		assertEquals(project + ": is result.json in the output folder " + dir + ", which estimate replaces; choose " +
			"another --out", e.getMessage());
		OutputFolder.refuseBeingAnOutput(project, dir.resolve("elsewhere"), "estimate", NAMES);
	}
}
